algo: ppo
best_mean_team_return: -12.619266153372461
commit: 06e1a81
env: communication
final_eval_episodes: 100
final_mean_team_return: -13.860910254639107
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.4434463870333339
    std: 0.2976429799164191
  reached:
    mean: 0.04
    std: 0.19595917942265423
final_std_team_return: 11.368088096437283
interrupted: null
model: /work/bench/communication_main/communication-ppo-team-s1/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-s1/ppo/communication_1
seed: 1
timesteps_per_s: 3643.4
wall_time_s: 1372.7
