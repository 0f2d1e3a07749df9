algo: rmappo
best_mean_team_return: -36.7070798752385
commit: '5112361'
env: spread
final_eval_episodes: 100
final_mean_team_return: -34.002761533975104
final_metrics:
  collisions:
    mean: 0.25
    std: 0.4330127018922193
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.21
    std: 0.45376205218153715
final_std_team_return: 9.893178355684945
interrupted: null
model: /work/bench/recurrent_spread/spread-rmappo-team-s1/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread/spread-rmappo-team-s1/rmappo/spread_1
seed: 1
timesteps_per_s: 1255.1
wall_time_s: 1595.9
