algo: ppo
best_mean_team_return: -36.71125404142863
commit: c60517b
discriminator_agent_accuracy: 0.72421875
discriminator_d_agent: 0.4985162496566772
discriminator_d_expert: 0.5011699318885804
discriminator_expert_accuracy: 0.67578125
discriminator_grad_penalty: 0.0001364196839858778
discriminator_loss: 0.49872692227363585
discriminator_share_entropy: 1.0985996836561034
env: spread
final_eval_episodes: 100
final_mean_team_return: -31.925183813137902
final_metrics:
  collisions:
    mean: 0.16
    std: 0.3666060555964672
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.21
    std: 0.4752893855326458
final_std_team_return: 8.887497295893402
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s1/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2448.4
wall_time_s: 818.1
