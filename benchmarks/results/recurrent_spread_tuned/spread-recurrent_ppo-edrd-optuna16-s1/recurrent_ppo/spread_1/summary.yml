algo: recurrent_ppo
best_mean_team_return: -27.63177268801424
commit: fd14a40
discriminator_agent_accuracy: 0.21249999999999997
discriminator_d_agent: 0.49825258553028107
discriminator_d_expert: 0.5013262659311295
discriminator_expert_accuracy: 0.826171875
discriminator_grad_penalty: 4.557382126222364e-05
discriminator_loss: 0.12444538064301015
discriminator_share_entropy: 1.0978050362669438
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.38013636279006
final_metrics:
  collisions:
    mean: 0.14
    std: 0.34698703145794946
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.67
    std: 0.7753063910480811
final_std_team_return: 7.099268983477876
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-edrd-optuna16-s1/recurrent_ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread_tuned/spread-recurrent_ppo-edrd-optuna16-s1/recurrent_ppo/spread_1
seed: 1
timesteps_per_s: 2778.4
wall_time_s: 720.9
