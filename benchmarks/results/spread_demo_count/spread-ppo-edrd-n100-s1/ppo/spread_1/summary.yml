algo: ppo
best_mean_team_return: -38.763552767497025
commit: b8da552
discriminator_agent_accuracy: 0.7671875
discriminator_d_agent: 0.2306974023580551
discriminator_d_expert: 0.756280815601349
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0006772264838218689
discriminator_loss: 0.18736134469509125
discriminator_share_entropy: 1.0982366354041753
env: spread
final_eval_episodes: 100
final_mean_team_return: -32.46295581132906
final_metrics:
  collisions:
    mean: 0.28
    std: 0.530659966456864
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.16
    std: 0.417612260356422
final_std_team_return: 8.553630478834974
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s1/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2743.3
wall_time_s: 730.1
