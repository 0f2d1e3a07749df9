algo: ppo
best_mean_team_return: -7.965529803324858
commit: 06e1a81
discriminator_agent_accuracy: 0.565625
discriminator_agent_accuracy/listener: 0.5093749999999999
discriminator_agent_accuracy/speaker: 0.6218750000000001
discriminator_d_agent: 0.49213458001613614
discriminator_d_agent/listener: 0.49100036621093746
discriminator_d_agent/speaker: 0.4932687938213348
discriminator_d_expert: 0.5202858328819275
discriminator_d_expert/listener: 0.5269267320632934
discriminator_d_expert/speaker: 0.5136449337005615
discriminator_expert_accuracy: 0.571484375
discriminator_expert_accuracy/listener: 0.69921875
discriminator_expert_accuracy/speaker: 0.44375
discriminator_grad_penalty: 0.000305476247194747
discriminator_grad_penalty/listener: 0.0005603687721304596
discriminator_grad_penalty/speaker: 5.058372225903441e-05
discriminator_loss: 0.48974656164646146
discriminator_loss/listener: 0.48507567644119265
discriminator_loss/speaker: 0.49441744685173034
discriminator_share_entropy: 0.6804818456352076
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.892756058359057
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.09768241087802658
    std: 0.06925282046398411
  reached:
    mean: 0.64
    std: 0.48000000000000004
final_std_team_return: 8.84695828058128
interrupted: null
model: /work/bench/communication_main/communication-ppo-edrd-s1/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/communication_main/communication-ppo-edrd-s1/ppo/communication_1
seed: 1
timesteps_per_s: 2611.8
wall_time_s: 1914.9
