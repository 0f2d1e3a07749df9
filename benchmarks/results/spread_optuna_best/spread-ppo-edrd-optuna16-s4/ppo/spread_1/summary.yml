algo: ppo
best_mean_team_return: -16.143532666759437
commit: 2c81f4d
discriminator_agent_accuracy: 0.8701171875
discriminator_d_agent: 0.4945678189396858
discriminator_d_expert: 0.505570787191391
discriminator_expert_accuracy: 0.33242187500000003
discriminator_grad_penalty: 0.00016669653487042527
discriminator_loss: 0.12183109745383264
discriminator_share_entropy: 1.098020240125605
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.810873214521365
final_metrics:
  collisions:
    mean: 0.14
    std: 0.34698703145794946
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.27
    std: 0.8701149349367587
final_std_team_return: 6.236030909111143
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4383.8
wall_time_s: 1140.8
