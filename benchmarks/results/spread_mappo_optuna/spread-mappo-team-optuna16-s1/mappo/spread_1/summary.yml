algo: mappo
best_mean_team_return: -18.8255884937835
commit: 117cd4f
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.22296258967511
final_metrics:
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.07
    std: 0.951367436903324
final_std_team_return: 6.827486410557383
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s1/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s1/mappo/spread_1
seed: 1
timesteps_per_s: 3934.4
wall_time_s: 1271.2
