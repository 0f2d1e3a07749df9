algo: ppo
best_mean_team_return: -37.00613863508978
commit: c60517b
discriminator_agent_accuracy: 0.8171875000000001
discriminator_d_agent: 0.16538763046264648
discriminator_d_expert: 0.7764069199562074
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0006132107228040695
discriminator_loss: 0.14175882339477539
discriminator_share_entropy: 1.0984100454205608
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.51189064364442
final_metrics:
  collisions:
    mean: 0.23
    std: 0.48692915295759404
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.13
    std: 0.364828726939094
final_std_team_return: 8.900243872466294
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s2/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2625.9
wall_time_s: 762.8
