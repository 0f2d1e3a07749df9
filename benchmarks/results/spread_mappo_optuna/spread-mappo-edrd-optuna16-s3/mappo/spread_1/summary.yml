algo: mappo
best_mean_team_return: -15.64355037710699
commit: '9862066'
discriminator_agent_accuracy: 0.8705078125
discriminator_d_agent: 0.49502988755702976
discriminator_d_expert: 0.5052538126707077
discriminator_expert_accuracy: 0.3150390624999999
discriminator_grad_penalty: 0.00015928517168504187
discriminator_loss: 0.1220832247287035
discriminator_share_entropy: 1.0980375643238465
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.5575047084377
final_metrics:
  collisions:
    mean: 0.1
    std: 0.3
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.96
    std: 0.9046546302318912
final_std_team_return: 7.718979799534398
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s3/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s3/mappo/spread_1
seed: 3
timesteps_per_s: 2872.7
wall_time_s: 1741.0
