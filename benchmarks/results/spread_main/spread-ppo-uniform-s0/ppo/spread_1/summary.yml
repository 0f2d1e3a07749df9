algo: ppo
best_mean_team_return: -27.32612489397518
commit: e744290
env: spread
final_eval_episodes: 100
final_mean_team_return: -24.781799176703473
final_metrics:
  collisions:
    mean: 0.26
    std: 0.482078831727758
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.53
    std: 0.7135124385741288
final_std_team_return: 6.7327509331050415
interrupted: null
model: /work/bench/spread_main/spread-ppo-uniform-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_main/spread-ppo-uniform-s0/ppo/spread_1
seed: 0
timesteps_per_s: 3117.2
wall_time_s: 1604.4
