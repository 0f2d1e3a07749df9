algo: mappo
best_mean_team_return: 1.4000000745058059
commit: 168828d
discriminator_agent_accuracy: 0.94921875
discriminator_d_agent: 0.283718228340149
discriminator_d_expert: 0.7088461995124817
discriminator_expert_accuracy: 0.984375
discriminator_grad_penalty: 3.4263633278897035e-05
discriminator_loss: 0.01742917913943529
discriminator_share_entropy: 0.7611381634918576
env: smax-3m
final_eval_episodes: 32
final_mean_team_return: 0.8312500445172191
final_metrics:
  ally_units_alive:
    mean: 1.75
    std: 0.9682458365518543
  battle_won:
    mean: 0.28125
    std: 0.4496092053105675
  enemy_health_left:
    mean: 0.4500000106636435
    std: 0.3711842957556629
  ep_length:
    mean: 71.0625
    std: 33.64050525408321
  episode_length:
    mean: 71.0625
    std: 33.64050525408321
  win_rate:
    mean: 0.28125
    std: 0.4496092053105675
final_std_team_return: 0.770098226724066
interrupted: null
model: /work/bench/smax_uncertain_d/smax-3m-mappo-edrd-gp100_smooth25-s0/mappo/smax-3m_1/smax-3m.zip
n_timesteps: 6000000
num_timesteps: 6000000
reward: edrd
run_folder: /work/bench/smax_uncertain_d/smax-3m-mappo-edrd-gp100_smooth25-s0/mappo/smax-3m_1
seed: 0
timesteps_per_s: 1665.3
wall_time_s: 3602.9
