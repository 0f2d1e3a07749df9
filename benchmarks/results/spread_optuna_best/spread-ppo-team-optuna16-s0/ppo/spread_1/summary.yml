algo: ppo
best_mean_team_return: -18.74126464405807
commit: c60517b
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.73577186501104
final_metrics:
  collisions:
    mean: 0.18
    std: 0.43312815655415426
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.12
    std: 0.8863407922464136
final_std_team_return: 6.745356615107151
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s0/ppo/spread_1
seed: 0
timesteps_per_s: 2860.1
wall_time_s: 1748.6
