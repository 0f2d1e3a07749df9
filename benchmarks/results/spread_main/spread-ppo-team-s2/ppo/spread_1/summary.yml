algo: ppo
best_mean_team_return: -36.19293396959315
commit: 7962aab
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.7170131578268
final_metrics:
  collisions:
    mean: 0.06
    std: 0.23748684174075832
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.16
    std: 0.36660605559646725
final_std_team_return: 9.477645485984539
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2576.8
wall_time_s: 1940.8
