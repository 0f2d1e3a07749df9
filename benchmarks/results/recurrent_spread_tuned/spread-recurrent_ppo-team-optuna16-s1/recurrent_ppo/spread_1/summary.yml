algo: recurrent_ppo
best_mean_team_return: -26.670776908818077
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -24.989504902487006
final_metrics:
  collisions:
    mean: 0.25
    std: 0.47696960070847283
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.66
    std: 0.6666333324999583
final_std_team_return: 7.049563925264232
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-team-optuna16-s1/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-team-optuna16-s1/recurrent_ppo/spread_1
seed: 1
timesteps_per_s: 2914.5
wall_time_s: 687.2
