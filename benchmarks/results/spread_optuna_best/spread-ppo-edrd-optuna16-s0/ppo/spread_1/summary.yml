algo: ppo
best_mean_team_return: -18.34577669005511
commit: c60517b
discriminator_agent_accuracy: 0.3517578125
discriminator_d_agent: 0.4761015802621841
discriminator_d_expert: 0.5241563796997071
discriminator_expert_accuracy: 1.0000000000000002
discriminator_grad_penalty: 0.0002541462861699983
discriminator_loss: 0.1117085624486208
discriminator_share_entropy: 1.0965274275296037
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.55819320729363
final_metrics:
  collisions:
    mean: 0.12
    std: 0.3249615361854384
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.05
    std: 0.8760707733967616
final_std_team_return: 7.7761533794981625
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s0/ppo/spread_1
seed: 0
timesteps_per_s: 3126.8
wall_time_s: 1599.5
