algo: ppo
best_mean_team_return: -51.030944152193186
commit: b8da552
discriminator_agent_accuracy: 0.99609375
discriminator_d_agent: 0.023123227432370184
discriminator_d_expert: 0.9593494057655335
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00012939979787915946
discriminator_loss: 0.007808618433773518
discriminator_share_entropy: 1.0874567728885922
env: spread
final_eval_episodes: 100
final_mean_team_return: -49.55708783563569
final_metrics:
  collisions:
    mean: 0.15
    std: 0.3840572873934304
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.1
    std: 0.3
final_std_team_return: 11.75182332030433
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s1/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2682.8
wall_time_s: 746.6
