algo: ppo
best_mean_team_return: -16.49933896811457
commit: c60517b
discriminator_agent_accuracy: 0.4230468750000001
discriminator_d_agent: 0.48625808507204066
discriminator_d_expert: 0.5155051261186601
discriminator_expert_accuracy: 0.9855468749999999
discriminator_grad_penalty: 0.00028846529894508425
discriminator_loss: 0.1157753635197878
discriminator_share_entropy: 1.0978357829106427
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.921347739157945
final_metrics:
  collisions:
    mean: 0.16
    std: 0.39293765408777
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.25
    std: 0.852936105461599
final_std_team_return: 6.9725305555012245
interrupted: null
model: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s2/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_optuna_best/spread-ppo-edrd-optuna16-s2/ppo/spread_1
seed: 2
timesteps_per_s: 3518.5
wall_time_s: 1421.4
