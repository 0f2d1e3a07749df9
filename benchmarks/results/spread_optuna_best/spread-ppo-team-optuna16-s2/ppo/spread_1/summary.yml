algo: ppo
best_mean_team_return: -14.946889069840768
commit: 06e1a81
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.325824840896093
final_metrics:
  collisions:
    mean: 0.12
    std: 0.32496153618543844
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.98
    std: 0.8482924024179397
final_std_team_return: 6.078880054039869
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s2/ppo/spread_1
seed: 2
timesteps_per_s: 3721.5
wall_time_s: 1343.9
