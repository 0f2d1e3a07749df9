algo: ppo
best_mean_team_return: -23.187982713200263
commit: e744290
discriminator_agent_accuracy: 0.8187500000000001
discriminator_d_agent: 0.49719512462615967
discriminator_d_expert: 0.5007936954498291
discriminator_expert_accuracy: 0.5625
discriminator_grad_penalty: 0.00016166575078386814
discriminator_loss: 0.4980469763278961
discriminator_share_entropy: 1.0985966103651956
env: spread
final_eval_episodes: 100
final_mean_team_return: -22.381578262371384
final_metrics:
  collisions:
    mean: 0.21
    std: 0.40730823708832603
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.93
    std: 0.8031811750782011
final_std_team_return: 7.64357389128217
interrupted: null
model: /work/bench/spread_main/spread-ppo-edrd-s0/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_main/spread-ppo-edrd-s0/ppo/spread_1
seed: 0
timesteps_per_s: 3081.3
wall_time_s: 1623.1
