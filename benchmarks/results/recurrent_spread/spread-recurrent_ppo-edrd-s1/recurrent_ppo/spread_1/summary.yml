algo: recurrent_ppo
best_mean_team_return: -34.057798414275716
commit: '5112361'
discriminator_agent_accuracy: 0.7296875
discriminator_d_agent: 0.4985645890235901
discriminator_d_expert: 0.5011319160461426
discriminator_expert_accuracy: 0.66015625
discriminator_grad_penalty: 0.00011930628970731051
discriminator_loss: 0.49864096045494083
discriminator_share_entropy: 1.0986021118307674
env: spread
final_eval_episodes: 100
final_mean_team_return: -29.940408529585316
final_metrics:
  collisions:
    mean: 0.14
    std: 0.34698703145794946
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.32
    std: 0.5268775948927796
final_std_team_return: 8.299629324646617
interrupted: null
model: /work/bench/recurrent_spread/spread-recurrent_ppo-edrd-s1/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-recurrent_ppo-edrd-s1/recurrent_ppo/spread_1
seed: 1
timesteps_per_s: 1899.8
wall_time_s: 1054.3
