algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 10.0
commit: 3818b6b
env: formation-32-0.05
env_kwargs_resolved:
  collision_penalty: 10.0
  end_on_collision: true
  formation: null
  formation_coef: 0.5
  goal_reward: 10.0
  goals: null
  map_pool: train
  map_size: 32
  maps: null
  max_steps: null
  n_agents: 3
  n_maps: 100
  obstacle_density: 0.05
  park_on_goal: true
  render_mode: null
  reward_preset: R2
  seed: 0
  starts: null
  view_size: 9
exact_resume: true
final_eval_env_kwargs:
  map_pool: eval
  park_on_goal: true
  reward_preset: R2
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 6.8
final_metrics:
  agents_on_goal:
    mean: 2.55
    std: 1.0523782589924595
  collision:
    mean: 0.16
    std: 0.36660605559646725
  collisions:
    mean: 0.16
    std: 0.36660605559646725
  ep_length:
    mean: 59.68
    std: 11.971532901011466
  formation_loss:
    mean: 2.874874481829798
    std: 0.6365772519528039
  makespan:
    mean: 59.68
    std: 11.971532901011466
  mean_goal_distance:
    mean: 3.806666666666666
    std: 11.305768439164142
  mean_step_reward:
    mean: 0.05351144974421738
    std: 0.3405146523728221
  success:
    mean: 0.84
    std: 0.36660605559646725
  train_maps_collision:
    mean: 0.02
    std: 0.13999999999999999
  train_maps_success:
    mean: 0.97
    std: 0.17058722109231983
  train_maps_team_return:
    mean: 9.5
    std: 2.958039891549808
final_std_team_return: 7.332121111929344
final_train_maps_team_return: 9.5
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s0/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 541.6
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s0/rmappo/formation-32-0.05_1
seed: 0
timesteps_per_s: 3700.7
wall_time_s: 541.6
