algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 4.0
commit: 2bea6e4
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
final_mean_team_return: 4.1
final_metrics:
  agents_on_goal:
    mean: 2.12
    std: 1.3585286158193357
  collision:
    mean: 0.29
    std: 0.4537620521815371
  collisions:
    mean: 0.29
    std: 0.4537620521815371
  ep_length:
    mean: 55.63
    std: 17.101260187483263
  formation_loss:
    mean: 0.9780316993110624
    std: 0.3754317776600609
  makespan:
    mean: 55.63
    std: 17.101260187483263
  mean_goal_distance:
    mean: 7.363333333333333
    std: 15.45316184834389
  mean_step_reward:
    mean: -0.16537327897536713
    std: 1.0164639040510628
  success:
    mean: 0.7
    std: 0.45825756949558394
  train_maps_collision:
    mean: 0.19
    std: 0.3923009049186606
  train_maps_success:
    mean: 0.81
    std: 0.3923009049186606
  train_maps_team_return:
    mean: 6.2
    std: 7.846018098373213
final_std_team_return: 9.065870063044143
final_train_maps_team_return: 6.2
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s4/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 779.9
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s4/rmappo/formation-32-0.05_1
seed: 4
timesteps_per_s: 2570.0
wall_time_s: 779.9
