algo: ppo
bc_val_accuracy: 0.77
best_mean_team_return: -8.229373166472769
commit: fd14a40
env: communication
final_eval_episodes: 100
final_mean_team_return: -9.222666648210106
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.11387399050420839
    std: 0.06651535601811341
  reached:
    mean: 0.5
    std: 0.5
final_std_team_return: 8.922196462644587
interrupted: null
model: /work/bench/communication_main/communication-ppo-team-bc500-s1/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-bc500-s1/ppo/communication_1
seed: 1
timesteps_per_s: 4013.5
wall_time_s: 1246.1
