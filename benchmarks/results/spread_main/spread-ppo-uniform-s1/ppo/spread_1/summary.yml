algo: ppo
best_mean_team_return: -47.721832304291425
commit: 7962aab
env: spread
final_eval_episodes: 100
final_mean_team_return: -49.769086539536374
final_metrics:
  collisions:
    mean: 0.0
    std: 0.0
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.02
    std: 0.13999999999999999
final_std_team_return: 18.53731897774492
interrupted: null
model: /work/bench/spread_main/spread-ppo-uniform-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_main/spread-ppo-uniform-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2312.9
wall_time_s: 2162.3
