algo: mappo
best_mean_team_return: -43.02242987355072
commit: 4b10c57
env: spread
final_eval_episodes: 100
final_mean_team_return: -41.08250730194072
final_metrics:
  collisions:
    mean: 0.02
    std: 0.13999999999999999
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.09
    std: 0.28618176042508375
final_std_team_return: 10.040229518763425
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-team-s1/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo/spread-mappo-team-s1/mappo/spread_1
seed: 1
timesteps_per_s: 5620.4
wall_time_s: 889.8
