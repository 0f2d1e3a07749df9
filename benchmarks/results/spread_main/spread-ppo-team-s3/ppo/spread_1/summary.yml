algo: ppo
best_mean_team_return: -31.901273565241024
commit: 998d103
env: spread
final_eval_episodes: 100
final_mean_team_return: -27.961241027343952
final_metrics:
  collisions:
    mean: 0.22
    std: 0.41424630354415964
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.36
    std: 0.6248199740725324
final_std_team_return: 8.025547486708652
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-s3/ppo/spread_1
seed: 3
timesteps_per_s: 2263.1
wall_time_s: 2209.9
