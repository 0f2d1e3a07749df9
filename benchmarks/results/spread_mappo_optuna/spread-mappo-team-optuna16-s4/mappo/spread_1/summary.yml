algo: mappo
best_mean_team_return: -14.140902261432178
commit: 2c81f4d
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.525976797006752
final_metrics:
  collisions:
    mean: 0.09
    std: 0.28618176042508375
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.26
    std: 0.82
final_std_team_return: 6.185137450592268
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s4/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s4/mappo/spread_1
seed: 4
timesteps_per_s: 3214.7
wall_time_s: 1555.7
