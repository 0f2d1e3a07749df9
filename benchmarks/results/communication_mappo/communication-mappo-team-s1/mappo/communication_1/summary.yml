algo: mappo
best_mean_team_return: -7.731304419802662
commit: 117cd4f
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.665386902470265
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.035665528139893043
    std: 0.019362708359590246
  reached:
    mean: 1.0
    std: 0.0
final_std_team_return: 8.738846858882997
interrupted: null
model: /work/bench/communication_mappo/communication-mappo-team-s1/mappo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_mappo/communication-mappo-team-s1/mappo/communication_1
seed: 1
timesteps_per_s: 2516.1
wall_time_s: 1987.7
