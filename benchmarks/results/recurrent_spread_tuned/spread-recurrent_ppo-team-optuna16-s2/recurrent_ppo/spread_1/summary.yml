algo: recurrent_ppo
best_mean_team_return: -26.517456810471355
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -26.00806049169657
final_metrics:
  collisions:
    mean: 0.11
    std: 0.34336569426778796
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.56
    std: 0.6681317235396025
final_std_team_return: 7.7070507181884675
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-team-optuna16-s2/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: team
run_folder: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-team-optuna16-s2/recurrent_ppo/spread_1
seed: 2
timesteps_per_s: 3129.2
wall_time_s: 640.1
