algo: mappo
best_mean_team_return: -15.066906987962891
commit: 2c81f4d
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.369329221878395
final_metrics:
  collisions:
    mean: 0.15
    std: 0.3570714214271425
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.46
    std: 0.7405403432629448
final_std_team_return: 7.002088990883189
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s3/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s3/mappo/spread_1
seed: 3
timesteps_per_s: 3127.8
wall_time_s: 1599.0
