algo: ppo
best_mean_team_return: -22.492506002554073
commit: b8da552
discriminator_agent_accuracy: 0.7757812499999999
discriminator_d_agent: 0.49833101034164423
discriminator_d_expert: 0.5005908727645874
discriminator_expert_accuracy: 0.5203125
discriminator_grad_penalty: 0.0001062792944139801
discriminator_loss: 0.4988191962242127
discriminator_share_entropy: 1.0986014813722547
env: spread
final_eval_episodes: 100
final_mean_team_return: -22.963636381869648
final_metrics:
  collisions:
    mean: 0.24
    std: 0.44988887516807974
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.67
    std: 0.7490660852021002
final_std_team_return: 7.2321177122754525
interrupted: null
model: /work/bench/spread_main/spread-ppo-edrd-s4/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_main/spread-ppo-edrd-s4/ppo/spread_1
seed: 4
timesteps_per_s: 4339.6
wall_time_s: 1152.5
