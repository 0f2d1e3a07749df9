algo: ppo
bc_val_accuracy: 0.36666666666666664
best_mean_team_return: -25.536582651261675
commit: 7962aab
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.134447999459443
final_metrics:
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.69
    std: 0.6276145313805281
final_std_team_return: 7.128954660103371
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-bc500-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2458.2
wall_time_s: 2034.5
