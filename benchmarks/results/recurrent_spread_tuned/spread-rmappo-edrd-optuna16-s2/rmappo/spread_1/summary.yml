algo: rmappo
best_mean_team_return: -28.110019510451576
commit: fd14a40
discriminator_agent_accuracy: 0.6582031249999999
discriminator_d_agent: 0.49906953722238534
discriminator_d_expert: 0.5011347562074662
discriminator_expert_accuracy: 0.7759765625
discriminator_grad_penalty: 5.301295532262885e-05
discriminator_loss: 0.12450653351843358
discriminator_share_entropy: 1.0986015928278146
env: spread
final_eval_episodes: 100
final_mean_team_return: -25.637289393754735
final_metrics:
  collisions:
    mean: 0.17
    std: 0.40137264480778956
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.41
    std: 0.5847221562417488
final_std_team_return: 6.926494729227301
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-rmappo-edrd-optuna16-s2/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread_tuned/spread-rmappo-edrd-optuna16-s2/rmappo/spread_1
seed: 2
timesteps_per_s: 2468.0
wall_time_s: 811.6
