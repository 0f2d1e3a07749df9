algo: ppo
best_mean_team_return: -38.61969858963851
commit: b8da552
discriminator_agent_accuracy: 0.7523437500000001
discriminator_d_agent: 0.2978174090385437
discriminator_d_expert: 0.7026679635047912
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0014436314115300775
discriminator_loss: 0.23271613717079165
discriminator_share_entropy: 1.0972648189342102
env: spread
final_eval_episodes: 100
final_mean_team_return: -36.00543412136831
final_metrics:
  collisions:
    mean: 0.18
    std: 0.384187454245971
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.11
    std: 0.3433656942677879
final_std_team_return: 9.454289650680444
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s0/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s0/ppo/spread_1
seed: 0
timesteps_per_s: 2693.3
wall_time_s: 743.7
