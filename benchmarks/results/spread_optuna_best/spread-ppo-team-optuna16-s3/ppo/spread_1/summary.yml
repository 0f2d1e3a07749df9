algo: ppo
best_mean_team_return: -17.696640522445698
commit: 2c81f4d
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.355111924681754
final_metrics:
  collisions:
    mean: 0.1
    std: 0.3
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.22
    std: 0.8435638683585257
final_std_team_return: 7.173641664071921
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s3/ppo/spread_1
seed: 3
timesteps_per_s: 4286.8
wall_time_s: 1166.6
