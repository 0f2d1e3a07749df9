algo: rmappo
best_mean_team_return: 0.6999999999999991
commit: 998d103
discriminator_agent_accuracy: 1.0
discriminator_d_agent: 0.009320678189396858
discriminator_d_expert: 0.9830818891525268
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0001334706787019968
discriminator_loss: 0.00211133249104023
discriminator_share_entropy: 0.9189566485010633
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: -6.33
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 1.0
    std: 0.0
  collisions:
    mean: 1.0
    std: 0.0
  ep_length:
    mean: 4.99
    std: 6.781585360371128
  formation_loss:
    mean: 0.21998877636914804
    std: 0.29979416807182313
  makespan:
    mean: 4.99
    std: 6.781585360371128
  mean_goal_distance:
    mean: 56.33
    std: 6.284106053281476
  mean_step_reward:
    mean: -6.629061376795248
    std: 4.635501085833594
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 6.284106053281476
interrupted: null
model: /work/bench/formation_collisions/formation-32-0.15-rmappo-edrd-eq20-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_collisions/formation-32-0.15-rmappo-edrd-eq20-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 609.5
wall_time_s: 3288.5
