algo: mappo
best_mean_team_return: -7.757188239792375
commit: 117cd4f
discriminator_agent_accuracy: 0.553515625
discriminator_agent_accuracy/listener: 0.51171875
discriminator_agent_accuracy/speaker: 0.5953125
discriminator_d_agent: 0.4992978125810623
discriminator_d_agent/listener: 0.4986177921295167
discriminator_d_agent/speaker: 0.499977833032608
discriminator_d_expert: 0.5149242460727692
discriminator_d_expert/listener: 0.5248344421386719
discriminator_d_expert/speaker: 0.5050140500068665
discriminator_expert_accuracy: 0.50859375
discriminator_expert_accuracy/listener: 0.5734375
discriminator_expert_accuracy/speaker: 0.44375
discriminator_grad_penalty: 0.00026780908228829503
discriminator_grad_penalty/listener: 0.00046018257271498444
discriminator_grad_penalty/speaker: 7.543559186160565e-05
discriminator_loss: 0.49813962280750274
discriminator_loss/listener: 0.4928092062473297
discriminator_loss/speaker: 0.5034700393676758
discriminator_share_entropy: 0.6891116174951759
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.65066867964677
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.04084521765971602
    std: 0.019802777433002672
  reached:
    mean: 0.99
    std: 0.09949874371066199
final_std_team_return: 8.714895126062963
interrupted: null
model: /work/bench/communication_mappo/communication-mappo-edrd-s1/mappo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/communication_mappo/communication-mappo-edrd-s1/mappo/communication_1
seed: 1
timesteps_per_s: 2404.1
wall_time_s: 2080.3
