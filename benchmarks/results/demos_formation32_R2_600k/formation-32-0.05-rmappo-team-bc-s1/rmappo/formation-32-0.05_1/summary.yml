algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 1.0
commit: a1e7b8a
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
final_mean_team_return: -1.9
final_metrics:
  agents_on_goal:
    mean: 1.13
    std: 1.035905401086412
  collision:
    mean: 0.32
    std: 0.46647615158762396
  collisions:
    mean: 0.32
    std: 0.46647615158762396
  ep_length:
    mean: 87.34
    std: 50.55456853737355
  formation_loss:
    mean: 4.767097030370292
    std: 3.166371247053064
  makespan:
    mean: 87.34
    std: 50.55456853737355
  mean_goal_distance:
    mean: 20.38666666666667
    std: 20.274654127752708
  mean_step_reward:
    mean: -0.5841759734520278
    std: 1.2896783978940451
  success:
    mean: 0.13
    std: 0.33630343441600474
  train_maps_collision:
    mean: 0.22
    std: 0.4142463035441596
  train_maps_success:
    mean: 0.22
    std: 0.41424630354415964
  train_maps_team_return:
    mean: 0.0
    std: 6.6332495807108
final_std_team_return: 6.433506042586733
final_train_maps_team_return: 0.0
interrupted: null
model: /work/bench/demos_formation32_R2_600k/formation-32-0.05-rmappo-team-bc-s1/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 600000
num_timesteps: 603648
process_wall_time_s: 139.4
reward: team
run_folder: /work/bench/demos_formation32_R2_600k/formation-32-0.05-rmappo-team-bc-s1/rmappo/formation-32-0.05_1
seed: 1
timesteps_per_s: 4329.5
wall_time_s: 139.4
