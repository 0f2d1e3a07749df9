algo: mappo
best_mean_team_return: -14.710032674359516
commit: 117cd4f
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.469922999943105
final_metrics:
  collisions:
    mean: 0.08
    std: 0.2712931993250107
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.29
    std: 0.8636550237218561
final_std_team_return: 6.57204800351629
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s2/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s2/mappo/spread_1
seed: 2
timesteps_per_s: 3919.3
wall_time_s: 1276.0
