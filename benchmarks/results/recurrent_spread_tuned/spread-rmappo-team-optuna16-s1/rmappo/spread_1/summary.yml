algo: rmappo
best_mean_team_return: -29.82506029534436
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.8000697643009
final_metrics:
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.53
    std: 0.7273926037567333
final_std_team_return: 7.486769958365849
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-rmappo-team-optuna16-s1/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread_tuned/spread-rmappo-team-optuna16-s1/rmappo/spread_1
seed: 1
timesteps_per_s: 2413.0
wall_time_s: 830.1
