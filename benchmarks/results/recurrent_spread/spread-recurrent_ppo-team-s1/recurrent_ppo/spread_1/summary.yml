algo: recurrent_ppo
best_mean_team_return: -32.36310895240241
commit: '5112361'
env: spread
final_eval_episodes: 100
final_mean_team_return: -29.429563048330206
final_metrics:
  collisions:
    mean: 0.14
    std: 0.34698703145794946
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.32
    std: 0.5455272678794342
final_std_team_return: 7.909322875674027
interrupted: null
model: /work/bench/recurrent_spread/spread-recurrent_ppo-team-s1/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread/spread-recurrent_ppo-team-s1/recurrent_ppo/spread_1
seed: 1
timesteps_per_s: 1818.2
wall_time_s: 1101.6
