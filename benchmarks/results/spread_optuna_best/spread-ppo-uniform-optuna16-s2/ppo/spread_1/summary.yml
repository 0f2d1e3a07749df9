algo: ppo
best_mean_team_return: -16.57227390429085
commit: 06e1a81
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.912118309669243
final_metrics:
  collisions:
    mean: 0.08
    std: 0.30594117081556704
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.3
    std: 0.806225774829855
final_std_team_return: 7.351374755295479
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-uniform-optuna16-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_optuna_best/spread-ppo-uniform-optuna16-s2/ppo/spread_1
seed: 2
timesteps_per_s: 3770.4
wall_time_s: 1326.4
