algo: mappo
best_mean_team_return: -40.11414049515262
commit: 89d856f
env: spread
final_eval_episodes: 100
final_mean_team_return: -38.968345720105596
final_metrics:
  collisions:
    mean: 0.06
    std: 0.23748684174075832
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.12
    std: 0.3249615361854384
final_std_team_return: 10.797520426131468
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-team-s3/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo/spread-mappo-team-s3/mappo/spread_1
seed: 3
timesteps_per_s: 5540.8
wall_time_s: 902.6
