algo: ppo
best_mean_team_return: 32.666666666666664
commit: f403974
discriminator_agent_accuracy: 0.8968750000000001
discriminator_d_agent: 0.11445718258619308
discriminator_d_expert: 0.8929718136787415
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0010678742546588182
discriminator_loss: 0.09114229232072829
discriminator_share_entropy: 0.8570229613303891
env: formation-32-0.15
final_eval_env_kwargs:
  end_on_collision: false
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: -180.05333333333337
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.0
    std: 0.0
  collisions:
    mean: 19.89
    std: 45.58111341334259
  ep_length:
    mean: 128.0
    std: 0.0
  formation_loss:
    mean: 2.1323904670968687
    std: 1.4199919542347803
  makespan:
    mean: 128.0
    std: 0.0
  mean_goal_distance:
    mean: 41.15333333333333
    std: 12.311459882745199
  mean_step_reward:
    mean: -1.406666666666667
    std: 3.617463368409996
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 463.0353111564795
interrupted: null
model: /work/bench/formation_stable/formation-32-0.15-ppo-edrd-stable_blocked-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_stable/formation-32-0.15-ppo-edrd-stable_blocked-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 4494.1
wall_time_s: 446.0
