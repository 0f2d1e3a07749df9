algo: ppo
bc_val_accuracy: 0.38666666666666666
best_mean_team_return: -28.12617975158103
commit: 7962aab
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.58679509490925
final_metrics:
  collisions:
    mean: 0.15
    std: 0.3570714214271425
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.48
    std: 0.6241794613730896
final_std_team_return: 7.5279780442999
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-bc500-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2694.3
wall_time_s: 1856.2
