algo: ppo
best_mean_team_return: -42.64699999394112
commit: e744290
env: spread
final_eval_episodes: 100
final_mean_team_return: -42.063557883882325
final_metrics:
  collisions:
    mean: 0.06
    std: 0.23748684174075835
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.05
    std: 0.21794494717703367
final_std_team_return: 12.00915059663362
interrupted: null
model: /work/bench/spread_main/spread-ppo-uniform-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_main/spread-ppo-uniform-s3/ppo/spread_1
seed: 3
timesteps_per_s: 2783.8
wall_time_s: 1796.5
