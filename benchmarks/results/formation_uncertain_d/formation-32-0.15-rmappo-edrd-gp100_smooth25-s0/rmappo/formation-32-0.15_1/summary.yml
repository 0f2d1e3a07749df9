algo: rmappo
best_mean_team_return: 55.20000000000001
commit: f73b71e
discriminator_agent_accuracy: 0.9546874999999999
discriminator_d_agent: 0.2739639341831207
discriminator_d_expert: 0.7092563390731812
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 2.130270040652249e-05
discriminator_loss: 0.013876919820904731
discriminator_share_entropy: 1.0770297033326488
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 45.32333333333333
final_metrics:
  agents_on_goal:
    mean: 1.24
    std: 1.217538500417954
  collision:
    mean: 0.3
    std: 0.45825756949558394
  collisions:
    mean: 0.3
    std: 0.45825756949558394
  ep_length:
    mean: 79.36
    std: 45.32141215805174
  formation_loss:
    mean: 3.1365369050350647
    std: 2.606105804811289
  makespan:
    mean: 79.36
    std: 45.32141215805174
  mean_goal_distance:
    mean: 14.576666666666668
    std: 20.04638260523717
  mean_step_reward:
    mean: 0.3233051298663511
    std: 0.9570298216620475
  success:
    mean: 0.29
    std: 0.4537620521815371
final_std_team_return: 26.262751611783223
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1138.9
wall_time_s: 1760.0
