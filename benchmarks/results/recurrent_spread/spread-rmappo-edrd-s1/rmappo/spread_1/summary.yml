algo: rmappo
best_mean_team_return: -36.93857731510451
commit: '5112361'
discriminator_agent_accuracy: 0.57734375
discriminator_d_agent: 0.49784774780273433
discriminator_d_expert: 0.5014841318130493
discriminator_expert_accuracy: 0.74296875
discriminator_grad_penalty: 0.00016617678629700093
discriminator_loss: 0.49806570410728457
discriminator_share_entropy: 1.0985742106905336
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.51811219515966
final_metrics:
  collisions:
    mean: 0.17
    std: 0.47021271782034996
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.1
    std: 0.3
final_std_team_return: 8.55594823452512
interrupted: null
model: /work/bench/recurrent_spread/spread-rmappo-edrd-s1/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-rmappo-edrd-s1/rmappo/spread_1
seed: 1
timesteps_per_s: 1388.0
wall_time_s: 1443.1
