algo: recurrent_ppo
best_mean_team_return: -29.60637244828079
commit: fd14a40
discriminator_agent_accuracy: 0.24355468749999998
discriminator_d_agent: 0.4968602418899536
discriminator_d_expert: 0.5032182425260543
discriminator_expert_accuracy: 0.8236328125000001
discriminator_grad_penalty: 4.593843004840892e-05
discriminator_loss: 0.12391914241015911
discriminator_share_entropy: 1.096238410285455
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.31834772014713
final_metrics:
  collisions:
    mean: 0.18
    std: 0.38418745424597095
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.68
    std: 0.76
final_std_team_return: 7.048151404323087
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-edrd-optuna16-s2/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-edrd-optuna16-s2/recurrent_ppo/spread_1
seed: 2
timesteps_per_s: 2726.6
wall_time_s: 734.6
