algo: ppo
best_mean_team_return: -25.25291555244518
commit: da4ada5
env: spread
final_eval_episodes: 100
final_mean_team_return: -23.14734964356114
final_metrics:
  collisions:
    mean: 0.13
    std: 0.33630343441600474
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.94
    std: 0.7592101158440923
final_std_team_return: 7.33033847937641
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s0/ppo/spread_2/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s0/ppo/spread_2
seed: 0
timesteps_per_s: 5340.2
wall_time_s: 191.0
