algo: ppo
best_mean_team_return: -37.797220925370674
commit: b8da552
env: spread
final_eval_episodes: 100
final_mean_team_return: -35.907430113372385
final_metrics:
  collisions:
    mean: 0.19
    std: 0.3923009049186606
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.13
    std: 0.33630343441600474
final_std_team_return: 10.747415015483034
interrupted: null
model: /work/bench/spread_main/spread-ppo-uniform-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/spread_main/spread-ppo-uniform-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4540.7
wall_time_s: 1101.4
