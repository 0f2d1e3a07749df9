algo: ppo
best_mean_team_return: -17.395881802442567
commit: c60517b
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.557164003123283
final_metrics:
  collisions:
    mean: 0.16
    std: 0.3666060555964672
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.14
    std: 0.8487638069569177
final_std_team_return: 7.057076307859633
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-s1/ppo/spread_1
seed: 1
timesteps_per_s: 3257.7
wall_time_s: 1535.2
