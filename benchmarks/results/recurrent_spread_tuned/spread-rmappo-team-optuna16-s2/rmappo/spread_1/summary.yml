algo: rmappo
best_mean_team_return: -31.461865930314502
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -27.57936191041961
final_metrics:
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.41
    std: 0.6015812497078014
final_std_team_return: 7.453187256612235
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-rmappo-team-optuna16-s2/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread_tuned/spread-rmappo-team-optuna16-s2/rmappo/spread_1
seed: 2
timesteps_per_s: 2575.0
wall_time_s: 777.8
