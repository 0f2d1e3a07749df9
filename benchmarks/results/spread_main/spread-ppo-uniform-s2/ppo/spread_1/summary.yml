algo: ppo
best_mean_team_return: -33.36544904941556
commit: 7962aab
env: spread
final_eval_episodes: 100
final_mean_team_return: -27.44764962898359
final_metrics:
  collisions:
    mean: 0.08
    std: 0.2712931993250107
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.4
    std: 0.6164414002968976
final_std_team_return: 7.6760864967739595
interrupted: null
model: /work/bench/spread_main/spread-ppo-uniform-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_main/spread-ppo-uniform-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2635.2
wall_time_s: 1897.9
