algo: ppo
bc_val_accuracy: 0.4266666666666667
best_mean_team_return: -27.082497957390274
commit: 7e7d0d6
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.629505785680248
final_metrics:
  collisions:
    mean: 0.09
    std: 0.2861817604250837
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.56
    std: 0.7657675887630659
final_std_team_return: 7.796947568499028
interrupted: null
model: /work/bench/spread_main/spread-ppo-team-bc500-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s0/ppo/spread_1
seed: 0
timesteps_per_s: 3070.5
wall_time_s: 1628.8
