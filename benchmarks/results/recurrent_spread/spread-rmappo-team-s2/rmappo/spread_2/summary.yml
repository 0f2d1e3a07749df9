algo: rmappo
best_mean_team_return: -36.57713003198809
commit: '9862066'
env: spread
final_eval_episodes: 100
final_mean_team_return: -34.96808821277839
final_metrics:
  collisions:
    mean: 0.15
    std: 0.3570714214271425
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.11
    std: 0.31288975694324034
final_std_team_return: 10.566839587067001
interrupted: null
model: /work/bench/recurrent_spread/spread-rmappo-team-s2/rmappo/spread_2/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread/spread-rmappo-team-s2/rmappo/spread_2
seed: 2
timesteps_per_s: 804.0
wall_time_s: 1245.7
