algo: ppo
best_mean_team_return: -20.79024002018147
commit: e744290
discriminator_agent_accuracy: 0.709375
discriminator_d_agent: 0.49825264215469367
discriminator_d_expert: 0.5008436560630799
discriminator_expert_accuracy: 0.59921875
discriminator_grad_penalty: 0.00013698452385142444
discriminator_loss: 0.49879982471466067
discriminator_share_entropy: 1.098597900844399
env: spread
final_eval_episodes: 100
final_mean_team_return: -21.882896678595927
final_metrics:
  collisions:
    mean: 0.15
    std: 0.3570714214271425
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.06
    std: 0.8924124606929242
final_std_team_return: 6.272338784088323
interrupted: null
model: /work/bench/spread_main/spread-ppo-edrd-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_main/spread-ppo-edrd-s3/ppo/spread_1
seed: 3
timesteps_per_s: 2543.3
wall_time_s: 1966.4
