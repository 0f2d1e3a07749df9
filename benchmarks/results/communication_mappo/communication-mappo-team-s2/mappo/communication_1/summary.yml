algo: mappo
best_mean_team_return: -7.941404413193636
commit: '5112361'
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.539745590605719
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.03916996184204379
    std: 0.018221124341705666
  reached:
    mean: 1.0
    std: 0.0
final_std_team_return: 8.72857699900226
interrupted: null
model: /work/bench/communication_mappo/communication-mappo-team-s2/mappo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_mappo/communication-mappo-team-s2/mappo/communication_1
seed: 2
timesteps_per_s: 3721.3
wall_time_s: 1343.9
