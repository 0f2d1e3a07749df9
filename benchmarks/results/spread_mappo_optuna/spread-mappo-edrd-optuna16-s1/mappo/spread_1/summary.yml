algo: mappo
best_mean_team_return: -16.848697171910295
commit: 117cd4f
discriminator_agent_accuracy: 0.3458984375
discriminator_d_agent: 0.4713582456111909
discriminator_d_expert: 0.5270048677921294
discriminator_expert_accuracy: 1.0000000000000002
discriminator_grad_penalty: 0.00026471927121747286
discriminator_loss: 0.11013171710073948
discriminator_share_entropy: 1.097755081210821
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.82979917222696
final_metrics:
  collisions:
    mean: 0.16
    std: 0.39293765408777
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.09
    std: 0.8377947242612596
final_std_team_return: 6.16350790278932
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s1/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s1/mappo/spread_1
seed: 1
timesteps_per_s: 3722.5
wall_time_s: 1343.5
