algo: mappo
best_mean_team_return: -20.817111237050305
commit: 4b10c57
discriminator_agent_accuracy: 0.7578125
discriminator_d_agent: 0.49770658016204833
discriminator_d_expert: 0.5012366533279419
discriminator_expert_accuracy: 0.6124999999999999
discriminator_grad_penalty: 0.0001595360488863662
discriminator_loss: 0.49809472560882573
discriminator_share_entropy: 1.0985899413480098
env: spread
final_eval_episodes: 100
final_mean_team_return: -20.481234226721867
final_metrics:
  collisions:
    mean: 0.21
    std: 0.45376205218153715
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.47
    std: 0.8301204731844649
final_std_team_return: 6.977392286240002
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-edrd-s2/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo/spread-mappo-edrd-s2/mappo/spread_1
seed: 2
timesteps_per_s: 5259.9
wall_time_s: 950.8
