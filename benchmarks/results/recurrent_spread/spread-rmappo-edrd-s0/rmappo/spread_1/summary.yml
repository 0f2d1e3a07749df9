algo: rmappo
best_mean_team_return: -37.84041309463618
commit: '5112361'
discriminator_agent_accuracy: 0.690625
discriminator_d_agent: 0.4976667106151581
discriminator_d_expert: 0.5012323379516602
discriminator_expert_accuracy: 0.69140625
discriminator_grad_penalty: 0.00019320391584187746
discriminator_loss: 0.4983995020389557
discriminator_share_entropy: 1.098581105167889
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.97826287229047
final_metrics:
  collisions:
    mean: 0.1
    std: 0.33166247903553997
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.13
    std: 0.364828726939094
final_std_team_return: 9.945250536053212
interrupted: null
model: /work/bench/recurrent_spread/spread-rmappo-edrd-s0/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-rmappo-edrd-s0/rmappo/spread_1
seed: 0
timesteps_per_s: 1684.8
wall_time_s: 1188.8
