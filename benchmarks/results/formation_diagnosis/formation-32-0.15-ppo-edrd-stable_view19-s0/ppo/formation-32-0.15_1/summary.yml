algo: ppo
best_mean_team_return: 25.73333333333335
commit: f403974
discriminator_agent_accuracy: 0.99140625
discriminator_d_agent: 0.013177730329334735
discriminator_d_expert: 0.967209243774414
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0002095405448926613
discriminator_loss: 0.010620454512536525
discriminator_share_entropy: 0.8339624937274154
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
  view_size: 19
final_eval_episodes: 100
final_mean_team_return: 8.640000000000004
final_metrics:
  agents_on_goal:
    mean: 0.01
    std: 0.09949874371066199
  collision:
    mean: 0.34
    std: 0.4737087712930805
  collisions:
    mean: 0.34
    std: 0.4737087712930805
  ep_length:
    mean: 96.94
    std: 47.23405974506108
  formation_loss:
    mean: 2.9693195001257613
    std: 2.266606100502884
  makespan:
    mean: 96.94
    std: 47.23405974506108
  mean_goal_distance:
    mean: 47.959999999999994
    std: 16.375542739097227
  mean_step_reward:
    mean: -0.07133107501913986
    std: 0.5472184502060681
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 15.989696682551559
interrupted: null
model: /work/bench/formation_view/formation-32-0.15-ppo-edrd-stable_view19-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_view/formation-32-0.15-ppo-edrd-stable_view19-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 6441.2
wall_time_s: 311.2
