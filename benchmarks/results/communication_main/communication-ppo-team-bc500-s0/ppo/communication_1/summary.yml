algo: ppo
bc_val_accuracy: 0.665
best_mean_team_return: -8.261398517898588
commit: fd14a40
env: communication
final_eval_episodes: 100
final_mean_team_return: -9.046337975149493
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.13177489381417795
    std: 0.09948412400373022
  reached:
    mean: 0.44
    std: 0.4963869458396343
final_std_team_return: 8.688572821661491
interrupted: null
model: /work/bench/communication_main/communication-ppo-team-bc500-s0/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-bc500-s0/ppo/communication_1
seed: 0
timesteps_per_s: 3945.2
wall_time_s: 1267.7
