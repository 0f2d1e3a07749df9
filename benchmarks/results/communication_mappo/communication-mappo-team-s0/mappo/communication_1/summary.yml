algo: mappo
best_mean_team_return: -7.917586485208126
commit: 117cd4f
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.508471924577155
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.041839675636546135
    std: 0.016622968967023477
  reached:
    mean: 1.0
    std: 0.0
final_std_team_return: 8.619379647326788
interrupted: null
model: /work/bench/communication_mappo/communication-mappo-team-s0/mappo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_mappo/communication-mappo-team-s0/mappo/communication_1
seed: 0
timesteps_per_s: 2334.2
wall_time_s: 2142.6
