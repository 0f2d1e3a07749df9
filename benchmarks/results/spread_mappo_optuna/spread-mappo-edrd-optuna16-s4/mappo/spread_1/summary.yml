algo: mappo
best_mean_team_return: -17.744180312755862
commit: 2c81f4d
discriminator_agent_accuracy: 0.4869140625
discriminator_d_agent: 0.4808854326605797
discriminator_d_expert: 0.5198731482028962
discriminator_expert_accuracy: 0.9615234374999998
discriminator_grad_penalty: 0.00029967890732223167
discriminator_loss: 0.11186126470565795
discriminator_share_entropy: 1.0980718347797227
env: spread
final_eval_episodes: 100
final_mean_team_return: -19.39530601882727
final_metrics:
  collisions:
    mean: 0.12
    std: 0.3249615361854384
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.91
    std: 0.8842510955605315
final_std_team_return: 6.956176491779951
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s4/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s4/mappo/spread_1
seed: 4
timesteps_per_s: 3070.3
wall_time_s: 1628.9
