algo: mappo
best_mean_team_return: -17.19309388680208
commit: 117cd4f
discriminator_agent_accuracy: 0.4099609375
discriminator_d_agent: 0.4666546493768693
discriminator_d_expert: 0.5319866806268692
discriminator_expert_accuracy: 1.0000000000000002
discriminator_grad_penalty: 0.0003464896100922488
discriminator_loss: 0.10688533708453178
discriminator_share_entropy: 1.0972454054667233
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.720453015718366
final_metrics:
  collisions:
    mean: 0.13
    std: 0.33630343441600474
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.22
    std: 0.87840765023991
final_std_team_return: 7.1385971610514405
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s2/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s2/mappo/spread_1
seed: 2
timesteps_per_s: 3662.8
wall_time_s: 1365.4
