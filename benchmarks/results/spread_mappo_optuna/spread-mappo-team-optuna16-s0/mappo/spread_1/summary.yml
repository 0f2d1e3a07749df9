algo: mappo
best_mean_team_return: -17.281282927744464
commit: 117cd4f
env: spread
final_eval_episodes: 100
final_mean_team_return: -16.971999339254275
final_metrics:
  collisions:
    mean: 0.09
    std: 0.28618176042508375
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.48
    std: 0.8059776671843955
final_std_team_return: 6.810252811821465
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s0/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-team-optuna16-s0/mappo/spread_1
seed: 0
timesteps_per_s: 3657.1
wall_time_s: 1367.5
