algo: ppo
bc_val_accuracy: 0.3433333333333333
best_mean_team_return: -24.574056705294883
commit: 2c81f4d
env: spread
final_eval_episodes: 100
final_mean_team_return: -24.643140344028357
final_metrics:
  collisions:
    mean: 0.2
    std: 0.4
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.63
    std: 0.7437069315261221
final_std_team_return: 7.8615759172982544
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s3/ppo/spread_1
seed: 3
timesteps_per_s: 4551.9
wall_time_s: 1098.7
