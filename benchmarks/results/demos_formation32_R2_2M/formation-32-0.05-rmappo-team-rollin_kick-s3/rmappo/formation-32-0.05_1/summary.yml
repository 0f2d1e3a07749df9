algo: rmappo
best_mean_team_return: 10.0
commit: 2ebf2ce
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
final_mean_team_return: 6.3
final_metrics:
  agents_on_goal:
    mean: 2.49
    std: 1.0723339032223125
  collision:
    mean: 0.16
    std: 0.36660605559646725
  collisions:
    mean: 0.16
    std: 0.36660605559646725
  ep_length:
    mean: 71.03
    std: 22.54837244680866
  formation_loss:
    mean: 3.683491753058038
    std: 1.8267481873138132
  makespan:
    mean: 71.03
    std: 22.54837244680866
  mean_goal_distance:
    mean: 5.91
    std: 14.332934490574887
  mean_step_reward:
    mean: -0.005454111949330147
    std: 0.4023633431077264
  success:
    mean: 0.79
    std: 0.4073082370883261
  train_maps_collision:
    mean: 0.06
    std: 0.23748684174075835
  train_maps_success:
    mean: 0.91
    std: 0.2861817604250837
  train_maps_team_return:
    mean: 8.5
    std: 4.9749371855331
final_std_team_return: 7.43706931526122
final_train_maps_team_return: 8.5
guide_timesteps: 511206
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-rollin_kick-s3/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 1488864
process_wall_time_s: 500.7
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-rollin_kick-s3/rmappo/formation-32-0.05_1
seed: 3
timesteps_per_s: 2973.5
wall_time_s: 500.7
