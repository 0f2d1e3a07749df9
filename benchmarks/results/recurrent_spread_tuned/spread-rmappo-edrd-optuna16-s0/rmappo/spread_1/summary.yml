algo: rmappo
best_mean_team_return: -29.890834679425105
commit: fd14a40
discriminator_agent_accuracy: 0.20605468749999997
discriminator_d_agent: 0.4981623411178589
discriminator_d_expert: 0.501324725151062
discriminator_expert_accuracy: 0.8382812500000001
discriminator_grad_penalty: 5.688018663931871e-05
discriminator_loss: 0.12437843829393384
discriminator_share_entropy: 1.0980676582994344
env: spread
final_eval_episodes: 100
final_mean_team_return: -27.348295153024246
final_metrics:
  collisions:
    mean: 0.19
    std: 0.39230090491866065
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.36
    std: 0.48
final_std_team_return: 8.394610341331424
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-rmappo-edrd-optuna16-s0/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread_tuned/spread-rmappo-edrd-optuna16-s0/rmappo/spread_1
seed: 0
timesteps_per_s: 2630.6
wall_time_s: 761.4
