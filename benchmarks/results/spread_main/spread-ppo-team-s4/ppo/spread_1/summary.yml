algo: ppo
best_mean_team_return: -20.593088854865435
commit: b8da552
env: spread
final_eval_episodes: 100
final_mean_team_return: -23.783293517333483
final_metrics:
  collisions:
    mean: 0.23
    std: 0.48692915295759404
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.76
    std: 0.7364781055808788
final_std_team_return: 7.1783512684811654
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4438.2
wall_time_s: 1126.9
