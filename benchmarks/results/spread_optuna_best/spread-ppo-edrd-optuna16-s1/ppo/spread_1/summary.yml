algo: ppo
best_mean_team_return: -17.232535187018726
commit: c60517b
discriminator_agent_accuracy: 0.38359375000000007
discriminator_d_agent: 0.46880303323268885
discriminator_d_expert: 0.5275061637163162
discriminator_expert_accuracy: 1.0000000000000002
discriminator_grad_penalty: 0.00026211771546513774
discriminator_loss: 0.10797012895345687
discriminator_share_entropy: 1.0977707864368083
env: spread
final_eval_episodes: 100
final_mean_team_return: -18.19214588414725
final_metrics:
  collisions:
    mean: 0.07
    std: 0.25514701644346144
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.91
    std: 0.8257723657279893
final_std_team_return: 6.518896767677774
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s1/ppo/spread_1
seed: 1
timesteps_per_s: 3072.6
wall_time_s: 1627.7
