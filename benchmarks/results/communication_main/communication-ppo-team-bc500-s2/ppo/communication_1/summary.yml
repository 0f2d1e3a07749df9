algo: ppo
bc_val_accuracy: 0.655
best_mean_team_return: -8.335844038114272
commit: fd14a40
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.976188035864086
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.1221955659049462
    std: 0.08526038680255567
  reached:
    mean: 0.52
    std: 0.4995998398718718
final_std_team_return: 8.714997496392996
interrupted: null
model: /work/bench/communication_main/communication-ppo-team-bc500-s2/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-bc500-s2/ppo/communication_1
seed: 2
timesteps_per_s: 3955.2
wall_time_s: 1264.5
