algo: ppo
best_mean_team_return: -8.224822415545566
commit: 06e1a81
env: communication
final_eval_episodes: 100
final_mean_team_return: -9.053924164774886
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.11759257206512645
    std: 0.08349529998063746
  reached:
    mean: 0.49
    std: 0.49989998999799945
final_std_team_return: 8.95538612849341
interrupted: null
model: /work/bench/communication_main/communication-ppo-team-s2/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-s2/ppo/communication_1
seed: 2
timesteps_per_s: 3468.4
wall_time_s: 1442.0
