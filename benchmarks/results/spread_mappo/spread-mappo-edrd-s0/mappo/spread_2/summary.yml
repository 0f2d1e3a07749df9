algo: mappo
best_mean_team_return: -20.559486651330776
commit: b74a5e6
discriminator_agent_accuracy: 0.7781250000000001
discriminator_d_agent: 0.4973345816135406
discriminator_d_expert: 0.5008636951446532
discriminator_expert_accuracy: 0.58125
discriminator_grad_penalty: 0.00017707327206153425
discriminator_loss: 0.4982704520225525
discriminator_share_entropy: 1.098599189474091
env: spread
final_eval_episodes: 100
final_mean_team_return: -20.547688551889895
final_metrics:
  collisions:
    mean: 0.22
    std: 0.41424630354415964
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.4
    std: 0.8246211251235321
final_std_team_return: 7.381500423346419
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-edrd-s0/mappo/spread_2/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo/spread-mappo-edrd-s0/mappo/spread_2
seed: 0
timesteps_per_s: 5094.4
wall_time_s: 949.1
