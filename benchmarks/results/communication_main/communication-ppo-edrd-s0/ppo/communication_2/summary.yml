algo: ppo
best_mean_team_return: -8.03591085861516
commit: 3f60377
discriminator_agent_accuracy: 0.698046875
discriminator_agent_accuracy/listener: 0.62734375
discriminator_agent_accuracy/speaker: 0.76875
discriminator_d_agent: 0.4647644639015197
discriminator_d_agent/listener: 0.46095551848411553
discriminator_d_agent/speaker: 0.4685734093189239
discriminator_d_expert: 0.5324488639831544
discriminator_d_expert/listener: 0.5380505204200745
discriminator_d_expert/speaker: 0.5268472075462342
discriminator_expert_accuracy: 0.6109375
discriminator_expert_accuracy/listener: 0.73125
discriminator_expert_accuracy/speaker: 0.49062500000000003
discriminator_grad_penalty: 0.0005254752859400469
discriminator_grad_penalty/listener: 0.001011864247266203
discriminator_grad_penalty/speaker: 3.908632461389061e-05
discriminator_loss: 0.45434530377387994
discriminator_loss/listener: 0.4461688756942749
discriminator_loss/speaker: 0.46252173185348505
discriminator_share_entropy: 0.6710162260849579
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.720754518670095
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.08225880349670103
    std: 0.04764996140630439
  reached:
    mean: 0.73
    std: 0.44395945760846234
final_std_team_return: 8.677068168099737
interrupted: null
model: /work/bench/communication_main/communication-ppo-edrd-s0/ppo/communication_2/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/communication_main/communication-ppo-edrd-s0/ppo/communication_2
seed: 0
timesteps_per_s: 2512.7
wall_time_s: 1434.5
