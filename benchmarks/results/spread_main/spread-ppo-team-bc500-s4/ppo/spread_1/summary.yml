algo: ppo
bc_val_accuracy: 0.41333333333333333
best_mean_team_return: -22.68154952388117
commit: b8da552
env: spread
final_eval_episodes: 100
final_mean_team_return: -24.513829348309496
final_metrics:
  collisions:
    mean: 0.1
    std: 0.3
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.68
    std: 0.7599999999999999
final_std_team_return: 7.452550928735998
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-bc500-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4303.2
wall_time_s: 1162.2
