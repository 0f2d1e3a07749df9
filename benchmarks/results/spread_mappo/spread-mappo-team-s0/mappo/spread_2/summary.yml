algo: mappo
best_mean_team_return: -43.33954363437486
commit: b74a5e6
env: spread
final_eval_episodes: 100
final_mean_team_return: -38.022535821760904
final_metrics:
  collisions:
    mean: 0.1
    std: 0.3
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.11
    std: 0.3713488925525429
final_std_team_return: 10.314834113314529
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-team-s0/mappo/spread_2/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo/spread-mappo-team-s0/mappo/spread_2
seed: 0
timesteps_per_s: 5171.2
wall_time_s: 932.7
