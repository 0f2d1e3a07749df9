algo: ppo
best_mean_team_return: -18.9717009940887
commit: 06e1a81
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.016751884783222
final_metrics:
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.12
    std: 0.8280096617793781
final_std_team_return: 6.877862997767922
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-uniform-optuna16-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_optuna_best/spread-ppo-uniform-optuna16-s0/ppo/spread_1
seed: 0
timesteps_per_s: 3591.3
wall_time_s: 1392.6
