algo: ppo
best_mean_team_return: -38.92237526114293
commit: b8da552
discriminator_agent_accuracy: 0.815625
discriminator_d_agent: 0.49777055978775026
discriminator_d_expert: 0.5003665447235108
discriminator_expert_accuracy: 0.5343749999999999
discriminator_grad_penalty: 0.00014329130644910037
discriminator_loss: 0.49885685443878175
discriminator_share_entropy: 1.0986006562966548
env: spread
final_eval_episodes: 100
final_mean_team_return: -32.83761375335094
final_metrics:
  collisions:
    mean: 0.17
    std: 0.375632799419859
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.19
    std: 0.41701318923986097
final_std_team_return: 9.149504972489925
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s0/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s0/ppo/spread_1
seed: 0
timesteps_per_s: 2979.8
wall_time_s: 672.2
