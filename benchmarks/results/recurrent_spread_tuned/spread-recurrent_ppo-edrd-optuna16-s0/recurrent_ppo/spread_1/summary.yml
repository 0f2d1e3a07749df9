algo: recurrent_ppo
best_mean_team_return: -27.369314786869204
commit: fd14a40
discriminator_agent_accuracy: 0.37832031250000003
discriminator_d_agent: 0.4985994413495064
discriminator_d_expert: 0.5016296088695525
discriminator_expert_accuracy: 0.8310546875
discriminator_grad_penalty: 6.216761667019455e-05
discriminator_loss: 0.12415121123194697
discriminator_share_entropy: 1.0985645249594334
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.25390539445333
final_metrics:
  collisions:
    mean: 0.22
    std: 0.4377213725647858
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.46
    std: 0.6069596362197407
final_std_team_return: 7.034196013322734
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-edrd-optuna16-s0/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-edrd-optuna16-s0/recurrent_ppo/spread_1
seed: 0
timesteps_per_s: 2486.9
wall_time_s: 805.4
