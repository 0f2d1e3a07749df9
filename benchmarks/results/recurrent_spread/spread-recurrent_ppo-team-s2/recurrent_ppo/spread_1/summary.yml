algo: recurrent_ppo
best_mean_team_return: -36.406191167536846
commit: '5112361'
env: spread
final_eval_episodes: 100
final_mean_team_return: -31.68066514055737
final_metrics:
  collisions:
    mean: 0.09
    std: 0.28618176042508375
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.22
    std: 0.4142463035441596
final_std_team_return: 10.525354406541664
interrupted: null
model: /work/bench/recurrent_spread/spread-recurrent_ppo-team-s2/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread/spread-recurrent_ppo-team-s2/recurrent_ppo/spread_1
seed: 2
timesteps_per_s: 1333.0
wall_time_s: 1502.6
