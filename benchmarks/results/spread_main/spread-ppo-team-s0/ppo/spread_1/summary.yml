algo: ppo
best_mean_team_return: -45.478576167955985
commit: 7e7d0d6
env: spread
final_eval_episodes: 100
final_mean_team_return: -48.39538526876591
final_metrics:
  collisions:
    mean: 0.1
    std: 0.30000000000000004
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.06
    std: 0.23748684174075832
final_std_team_return: 13.99880383127037
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-s0/ppo/spread_1
seed: 0
timesteps_per_s: 3077.8
wall_time_s: 1624.9
