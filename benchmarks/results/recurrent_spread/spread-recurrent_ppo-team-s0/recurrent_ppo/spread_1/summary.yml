algo: recurrent_ppo
best_mean_team_return: -31.292199828445554
commit: '5112361'
env: spread
final_eval_episodes: 100
final_mean_team_return: -28.842726949667703
final_metrics:
  collisions:
    mean: 0.19
    std: 0.4170131892398609
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.32
    std: 0.5455272678794342
final_std_team_return: 7.841353108401025
interrupted: null
model: /work/bench/recurrent_spread/spread-recurrent_ppo-team-s0/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread/spread-recurrent_ppo-team-s0/recurrent_ppo/spread_1
seed: 0
timesteps_per_s: 1764.9
wall_time_s: 1134.9
