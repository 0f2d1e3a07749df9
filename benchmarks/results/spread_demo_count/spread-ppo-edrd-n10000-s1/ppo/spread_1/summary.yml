algo: ppo
best_mean_team_return: -38.263651586603864
commit: c60517b
discriminator_agent_accuracy: 0.6421874999999999
discriminator_d_agent: 0.49927006959915166
discriminator_d_expert: 0.5003094911575318
discriminator_expert_accuracy: 0.54609375
discriminator_grad_penalty: 7.985963893588632e-05
discriminator_loss: 0.49976823925971986
discriminator_share_entropy: 1.0986039037113984
env: spread
final_eval_episodes: 100
final_mean_team_return: -34.092184206656
final_metrics:
  collisions:
    mean: 0.3
    std: 0.4795831523312719
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.17
    std: 0.4013726448077896
final_std_team_return: 9.171589966684921
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s1/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2740.6
wall_time_s: 730.9
