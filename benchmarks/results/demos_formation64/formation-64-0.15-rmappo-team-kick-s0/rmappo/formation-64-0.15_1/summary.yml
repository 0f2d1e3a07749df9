algo: rmappo
best_mean_team_return: 127.0
commit: a1e7b8a
env: formation-64-0.15
env_kwargs_resolved:
  collision_penalty: 10.0
  end_on_collision: true
  formation: null
  formation_coef: 0.5
  goal_reward: 10.0
  goals: null
  map_pool: train
  map_size: 64
  maps: null
  max_steps: null
  n_agents: 3
  n_maps: 100
  obstacle_density: 0.15
  park_on_goal: true
  render_mode: null
  reward_preset: R0
  seed: 0
  starts: null
  view_size: 9
exact_resume: true
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 98.51333333333336
final_metrics:
  agents_on_goal:
    mean: 1.75
    std: 1.2519984025548914
  collision:
    mean: 0.36
    std: 0.48
  collisions:
    mean: 0.36
    std: 0.48
  ep_length:
    mean: 134.7
    std: 79.19160309022668
  formation_loss:
    mean: 5.076668443225175
    std: 3.380938444933708
  makespan:
    mean: 134.7
    std: 79.19160309022668
  mean_goal_distance:
    mean: 25.999999999999996
    std: 43.194701321136854
  mean_step_reward:
    mean: 0.5096965576282886
    std: 0.8870280809758009
  success:
    mean: 0.41
    std: 0.4918333050943175
  train_maps_collision:
    mean: 0.17
    std: 0.375632799419859
  train_maps_success:
    mean: 0.55
    std: 0.49749371855331
  train_maps_team_return:
    mean: 119.87666666666667
    std: 23.063566988265762
final_std_team_return: 49.498763620922894
final_train_maps_team_return: 119.87666666666667
interrupted: null
model: /work/bench/demos_formation64/formation-64-0.15-rmappo-team-kick-s0/rmappo/formation-64-0.15_1/formation-64-0.15.zip
n_timesteps: 5000000
num_timesteps: 5004288
process_wall_time_s: 1367.3
reward: team
run_folder: /work/bench/demos_formation64/formation-64-0.15-rmappo-team-kick-s0/rmappo/formation-64-0.15_1
seed: 0
timesteps_per_s: 3660.0
wall_time_s: 1367.3
