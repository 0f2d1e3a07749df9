algo: ppo
best_mean_team_return: -23.12245459922721
commit: 7962aab
discriminator_agent_accuracy: 0.80078125
discriminator_d_agent: 0.49757528305053705
discriminator_d_expert: 0.5004120707511902
discriminator_expert_accuracy: 0.5484375
discriminator_grad_penalty: 0.00012724057742161677
discriminator_loss: 0.4984578490257263
discriminator_share_entropy: 1.0985948128322172
env: spread
final_eval_episodes: 100
final_mean_team_return: -22.19217963794964
final_metrics:
  collisions:
    mean: 0.22
    std: 0.4377213725647858
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.91
    std: 0.8257723657279893
final_std_team_return: 6.904329664400299
interrupted: null
model: /work/bench/spread_main/spread-ppo-edrd-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_main/spread-ppo-edrd-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2539.8
wall_time_s: 1969.1
