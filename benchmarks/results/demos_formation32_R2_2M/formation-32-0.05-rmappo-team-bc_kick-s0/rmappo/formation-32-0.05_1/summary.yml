algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 6.0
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
final_mean_team_return: 4.5
final_metrics:
  agents_on_goal:
    mean: 2.18
    std: 1.306751697913571
  collision:
    mean: 0.25
    std: 0.4330127018922193
  collisions:
    mean: 0.25
    std: 0.4330127018922193
  ep_length:
    mean: 56.8
    std: 26.316534726289476
  formation_loss:
    mean: 0.9566011351154772
    std: 0.7814381679416906
  makespan:
    mean: 56.8
    std: 26.316534726289476
  mean_goal_distance:
    mean: 10.31
    std: 19.587709014697058
  mean_step_reward:
    mean: -0.3558391933548782
    std: 1.2720907948397127
  success:
    mean: 0.7
    std: 0.45825756949558394
  train_maps_collision:
    mean: 0.19
    std: 0.3923009049186606
  train_maps_success:
    mean: 0.79
    std: 0.4073082370883261
  train_maps_team_return:
    mean: 6.0
    std: 7.874007874011811
final_std_team_return: 8.645808232895291
final_train_maps_team_return: 6.0
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s0/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 797.3
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s0/rmappo/formation-32-0.05_1
seed: 0
timesteps_per_s: 2514.0
wall_time_s: 797.3
