algo: rmappo
best_mean_team_return: 63.33333333333333
commit: 2ebf2ce
env: formation-32-0.15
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
  park_on_goal: true
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 53.01
final_metrics:
  agents_on_goal:
    mean: 1.97
    std: 1.187055179846329
  collision:
    mean: 0.27
    std: 0.4439594576084623
  collisions:
    mean: 0.27
    std: 0.4439594576084623
  ep_length:
    mean: 74.93
    std: 36.33517717034004
  formation_loss:
    mean: 3.0656538811877443
    std: 1.8661145978581795
  makespan:
    mean: 74.93
    std: 36.33517717034004
  mean_goal_distance:
    mean: 8.896666666666668
    std: 15.645993097275738
  mean_step_reward:
    mean: 0.6026833099145306
    std: 0.871957714516582
  success:
    mean: 0.46
    std: 0.49839743177508444
  train_maps_collision:
    mean: 0.1
    std: 0.3
  train_maps_success:
    mean: 0.54
    std: 0.49839743177508444
  train_maps_team_return:
    mean: 60.720000000000006
    std: 13.557918555425665
final_std_team_return: 22.252163690052456
final_train_maps_team_return: 60.720000000000006
interrupted: null
model: /work/bench/demos_formation32_2M/formation-32-0.15-rmappo-team-kick-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 494.8
reward: team
run_folder: /work/bench/demos_formation32_2M/formation-32-0.15-rmappo-team-kick-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 4050.8
wall_time_s: 494.8
