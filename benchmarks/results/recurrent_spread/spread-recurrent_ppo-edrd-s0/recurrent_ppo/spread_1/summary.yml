algo: recurrent_ppo
best_mean_team_return: -32.92810737689663
commit: '5112361'
discriminator_agent_accuracy: 0.82265625
discriminator_d_agent: 0.4978275537490845
discriminator_d_expert: 0.500165855884552
discriminator_expert_accuracy: 0.5078125
discriminator_grad_penalty: 0.00012043066381011158
discriminator_loss: 0.49888416528701784
discriminator_share_entropy: 1.0986012611704803
env: spread
final_eval_episodes: 100
final_mean_team_return: -29.513375282094813
final_metrics:
  collisions:
    mean: 0.16
    std: 0.36660605559646725
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.33
    std: 0.5666568626602876
final_std_team_return: 8.39037117279039
interrupted: null
model: /work/bench/recurrent_spread/spread-recurrent_ppo-edrd-s0/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-recurrent_ppo-edrd-s0/recurrent_ppo/spread_1
seed: 0
timesteps_per_s: 1694.9
wall_time_s: 1181.7
