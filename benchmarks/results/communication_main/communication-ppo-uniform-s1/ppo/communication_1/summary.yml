algo: ppo
best_mean_team_return: -11.555806103343047
commit: 06e1a81
env: communication
final_eval_episodes: 100
final_mean_team_return: -11.936269867059973
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.3499974847696629
    std: 0.24085544017339314
  reached:
    mean: 0.1
    std: 0.3
final_std_team_return: 10.276912714494731
interrupted: null
model: /work/bench/communication_main/communication-ppo-uniform-s1/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/communication_main/communication-ppo-uniform-s1/ppo/communication_1
seed: 1
timesteps_per_s: 3703.8
wall_time_s: 1350.3
