algo: ppo
best_mean_team_return: -8.301818964521242
commit: 06e1a81
env: communication
final_eval_episodes: 100
final_mean_team_return: -9.01723222409973
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.12495649088814999
    std: 0.08987197871248452
  reached:
    mean: 0.52
    std: 0.49959983987187184
final_std_team_return: 8.901119736894364
interrupted: null
model: /work/bench/communication_main/communication-ppo-uniform-s2/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/communication_main/communication-ppo-uniform-s2/ppo/communication_1
seed: 2
timesteps_per_s: 3734.5
wall_time_s: 1339.2
