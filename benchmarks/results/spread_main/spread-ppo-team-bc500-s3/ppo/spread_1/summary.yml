algo: ppo
bc_val_accuracy: 0.3433333333333333
best_mean_team_return: -24.24219069888801
commit: 998d103
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.372530409933926
final_metrics:
  collisions:
    mean: 0.25
    std: 0.49749371855331
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.63
    std: 0.6731270311018568
final_std_team_return: 7.546607941784257
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-bc500-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s3/ppo/spread_1
seed: 3
timesteps_per_s: 2212.7
wall_time_s: 2260.2
