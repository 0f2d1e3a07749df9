algo: recurrent_ppo
best_mean_team_return: -33.004817217950446
commit: '5112361'
discriminator_agent_accuracy: 0.54921875
discriminator_d_agent: 0.4996347546577454
discriminator_d_expert: 0.5018011450767517
discriminator_expert_accuracy: 0.7429687500000001
discriminator_grad_penalty: 0.00011556304816622287
discriminator_loss: 0.4990054726600647
discriminator_share_entropy: 1.0986045600342351
env: spread
final_eval_episodes: 100
final_mean_team_return: -28.645438843608176
final_metrics:
  collisions:
    mean: 0.14
    std: 0.34698703145794946
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.41
    std: 0.6015812497078014
final_std_team_return: 7.706455818715911
interrupted: null
model: /work/bench/recurrent_spread/spread-recurrent_ppo-edrd-s2/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-recurrent_ppo-edrd-s2/recurrent_ppo/spread_1
seed: 2
timesteps_per_s: 1282.3
wall_time_s: 1562.0
