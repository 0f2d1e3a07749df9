algo: mappo
best_mean_team_return: -23.115516590873643
commit: 4b10c57
discriminator_agent_accuracy: 0.7296875
discriminator_d_agent: 0.4983048379421234
discriminator_d_expert: 0.5014392733573914
discriminator_expert_accuracy: 0.66796875
discriminator_grad_penalty: 0.00014453396433964372
discriminator_loss: 0.49833145141601554
discriminator_share_entropy: 1.0985990899239977
env: spread
final_eval_episodes: 100
final_mean_team_return: -21.765536187410024
final_metrics:
  collisions:
    mean: 0.21
    std: 0.4073082370883261
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.82
    std: 0.8047359815492284
final_std_team_return: 6.911312030750825
interrupted: null
model: /work/bench/spread_mappo/spread-mappo-edrd-s1/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo/spread-mappo-edrd-s1/mappo/spread_1
seed: 1
timesteps_per_s: 5375.8
wall_time_s: 930.3
