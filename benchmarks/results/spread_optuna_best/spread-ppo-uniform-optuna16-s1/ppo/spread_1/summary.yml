algo: ppo
best_mean_team_return: -18.329168363941232
commit: 06e1a81
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.23634679402553
final_metrics:
  collisions:
    mean: 0.12
    std: 0.32496153618543844
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.14
    std: 0.90575934993794
final_std_team_return: 6.9147480310903005
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-uniform-optuna16-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_optuna_best/spread-ppo-uniform-optuna16-s1/ppo/spread_1
seed: 1
timesteps_per_s: 3694.5
wall_time_s: 1353.7
