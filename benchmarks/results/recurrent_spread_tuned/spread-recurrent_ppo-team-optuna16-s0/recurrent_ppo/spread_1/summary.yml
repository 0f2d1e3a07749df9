algo: recurrent_ppo
best_mean_team_return: -27.016223656813168
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.865646925638135
final_metrics:
  collisions:
    mean: 0.2
    std: 0.4242640687119285
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.54
    std: 0.6545227268781428
final_std_team_return: 7.594134338657782
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-team-optuna16-s0/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-team-optuna16-s0/recurrent_ppo/spread_1
seed: 0
timesteps_per_s: 2380.8
wall_time_s: 841.3
