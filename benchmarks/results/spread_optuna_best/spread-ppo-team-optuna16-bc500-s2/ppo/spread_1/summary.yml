algo: ppo
bc_val_accuracy: 0.36666666666666664
best_mean_team_return: -23.91044596150599
commit: fd14a40
env: spread
final_eval_episodes: 100
final_mean_team_return: -24.263294122201707
final_metrics:
  collisions:
    mean: 0.13
    std: 0.33630343441600474
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.7
    std: 0.806225774829855
final_std_team_return: 7.322260209381987
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s2/ppo/spread_1
seed: 2
timesteps_per_s: 4611.0
wall_time_s: 1084.6
