algo: ppo
best_mean_team_return: -14.298183411074117
commit: 2c81f4d
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.640333719445334
final_metrics:
  collisions:
    mean: 0.09
    std: 0.28618176042508375
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.25
    std: 0.8046738469715541
final_std_team_return: 7.001494176847118
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4777.7
wall_time_s: 1046.8
