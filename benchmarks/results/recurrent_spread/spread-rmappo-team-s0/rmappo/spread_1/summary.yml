algo: rmappo
best_mean_team_return: -35.67862859986599
commit: '5112361'
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.85955991638592
final_metrics:
  collisions:
    mean: 0.07
    std: 0.25514701644346144
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.17
    std: 0.42555845661906433
final_std_team_return: 8.345990539703731
interrupted: null
model: /work/bench/recurrent_spread/spread-rmappo-team-s0/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread/spread-rmappo-team-s0/rmappo/spread_1
seed: 0
timesteps_per_s: 1775.1
wall_time_s: 1128.3
