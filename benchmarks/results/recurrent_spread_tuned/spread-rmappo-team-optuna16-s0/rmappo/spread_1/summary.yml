algo: rmappo
best_mean_team_return: -30.09055923063
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -28.863005619079953
final_metrics:
  collisions:
    mean: 0.13
    std: 0.33630343441600474
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.29
    std: 0.47528938553264577
final_std_team_return: 8.870370070456326
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-rmappo-team-optuna16-s0/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread_tuned/spread-rmappo-team-optuna16-s0/rmappo/spread_1
seed: 0
timesteps_per_s: 2641.6
wall_time_s: 758.2
