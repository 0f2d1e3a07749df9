algo: ppo
best_mean_team_return: -38.86281680519961
commit: c60517b
discriminator_agent_accuracy: 0.66875
discriminator_d_agent: 0.4990912199020386
discriminator_d_expert: 0.5006501913070679
discriminator_expert_accuracy: 0.57890625
discriminator_grad_penalty: 0.00011787096882471816
discriminator_loss: 0.4996351778507233
discriminator_share_entropy: 1.0985971615112147
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.51090489615407
final_metrics:
  collisions:
    mean: 0.28
    std: 0.47074409183759275
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.18
    std: 0.38418745424597095
final_std_team_return: 8.783812745118725
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s2/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2834.1
wall_time_s: 706.7
