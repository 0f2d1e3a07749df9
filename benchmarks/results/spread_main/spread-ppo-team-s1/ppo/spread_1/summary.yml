algo: ppo
best_mean_team_return: -40.375727155192834
commit: 7962aab
env: spread
final_eval_episodes: 100
final_mean_team_return: -35.66867929417672
final_metrics:
  collisions:
    mean: 0.29
    std: 0.47528938553264577
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.12
    std: 0.3249615361854384
final_std_team_return: 9.7432909784486
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2655.9
wall_time_s: 1883.1
