algo: ppo
bc_val_accuracy: 0.41333333333333333
best_mean_team_return: -21.60266148553551
commit: 2c81f4d
env: spread
final_eval_episodes: 100
final_mean_team_return: -23.279757531628114
final_metrics:
  collisions:
    mean: 0.11
    std: 0.34336569426778796
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.78
    std: 0.7691553809211764
final_std_team_return: 7.376454534286147
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4248.9
wall_time_s: 1177.1
