algo: mappo
best_mean_team_return: -21.22091395900776
commit: 4b10c57
env: spread
final_eval_episodes: 100
final_mean_team_return: -19.918729698732555
final_metrics:
  collisions:
    mean: 0.25
    std: 0.47696960070847283
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.21
    std: 0.8751571287488893
final_std_team_return: 6.4278226381413
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-team-s2/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo/spread-mappo-team-s2/mappo/spread_1
seed: 2
timesteps_per_s: 4844.8
wall_time_s: 1032.3
