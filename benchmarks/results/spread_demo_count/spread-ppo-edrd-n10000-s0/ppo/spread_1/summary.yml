algo: ppo
best_mean_team_return: -41.44545242486588
commit: b8da552
discriminator_agent_accuracy: 0.83203125
discriminator_d_agent: 0.4984333157539368
discriminator_d_expert: 0.4995778024196625
discriminator_expert_accuracy: 0.40859375
discriminator_grad_penalty: 8.214764966396615e-05
discriminator_loss: 0.4996867060661315
discriminator_share_entropy: 1.0986059676414501
env: spread
final_eval_episodes: 100
final_mean_team_return: -34.98820031166738
final_metrics:
  collisions:
    mean: 0.3
    std: 0.574456264653803
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.18
    std: 0.45563142999578066
final_std_team_return: 9.082939566512817
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s0/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s0/ppo/spread_1
seed: 0
timesteps_per_s: 2886.8
wall_time_s: 693.8
