algo: ppo
best_mean_team_return: -8.426630397840688
commit: 06e1a81
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.935545247481487
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.11055103659972813
    std: 0.09241328282771726
  reached:
    mean: 0.6
    std: 0.48989794855663565
final_std_team_return: 8.741759376780477
interrupted: null
model: /work/bench/communication_main/communication-ppo-team-s0/ppo/communication_2/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-s0/ppo/communication_2
seed: 0
timesteps_per_s: 2653.4
wall_time_s: 1813.8
