algo: ppo
best_mean_team_return: -8.651659384435224
commit: 06e1a81
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.903027255308231
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.10835644825278992
    std: 0.07341846508328431
  reached:
    mean: 0.52
    std: 0.4995998398718718
final_std_team_return: 8.791583580331318
interrupted: null
model: /work/bench/communication_main/communication-ppo-uniform-s0/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: uniform
run_folder: /work/bench/communication_main/communication-ppo-uniform-s0/ppo/communication_1
seed: 0
timesteps_per_s: 3688.2
wall_time_s: 1356.0
