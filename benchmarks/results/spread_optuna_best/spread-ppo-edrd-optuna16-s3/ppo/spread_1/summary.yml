algo: ppo
best_mean_team_return: -16.748276467812108
commit: 2c81f4d
discriminator_agent_accuracy: 0.8427734375
discriminator_d_agent: 0.4918244183063507
discriminator_d_expert: 0.5087928056716918
discriminator_expert_accuracy: 0.6123046875
discriminator_grad_penalty: 0.00019540124048944568
discriminator_loss: 0.11960410624742505
discriminator_share_entropy: 1.0978984945073913
env: spread
final_eval_episodes: 100
final_mean_team_return: -19.252843445254136
final_metrics:
  collisions:
    mean: 0.12
    std: 0.3249615361854384
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.9
    std: 0.9746794344808964
final_std_team_return: 8.20277068210589
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s3/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s3/ppo/spread_1
seed: 3
timesteps_per_s: 3842.6
wall_time_s: 1301.5
