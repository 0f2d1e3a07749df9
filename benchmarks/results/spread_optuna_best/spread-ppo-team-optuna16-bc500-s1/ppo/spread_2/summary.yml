algo: ppo
best_mean_team_return: -27.266611660226566
commit: da4ada5
env: spread
final_eval_episodes: 100
final_mean_team_return: -23.946974270980032
final_metrics:
  collisions:
    mean: 0.05
    std: 0.2179449471770337
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.74
    std: 0.7825599018605541
final_std_team_return: 6.996843651349978
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s1/ppo/spread_2/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s1/ppo/spread_2
seed: 1
timesteps_per_s: 5508.3
wall_time_s: 290.0
