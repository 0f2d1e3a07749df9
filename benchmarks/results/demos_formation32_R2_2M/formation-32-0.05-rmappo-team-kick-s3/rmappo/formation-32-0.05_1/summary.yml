algo: rmappo
best_mean_team_return: 8.0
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
final_mean_team_return: 7.5
final_metrics:
  agents_on_goal:
    mean: 2.66
    std: 0.8968834929911467
  collision:
    mean: 0.11
    std: 0.31288975694324034
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 76.06
    std: 16.618555893939764
  formation_loss:
    mean: 4.158714887831622
    std: 1.1721824039100983
  makespan:
    mean: 76.06
    std: 16.618555893939764
  mean_goal_distance:
    mean: 2.83
    std: 9.225748388793907
  mean_step_reward:
    mean: 0.03702363532390057
    std: 0.5188015595506079
  success:
    mean: 0.86
    std: 0.34698703145794946
  train_maps_collision:
    mean: 0.05
    std: 0.21794494717703367
  train_maps_success:
    mean: 0.92
    std: 0.2712931993250107
  train_maps_team_return:
    mean: 8.7
    std: 4.616275555033516
final_std_team_return: 6.383572667401852
final_train_maps_team_return: 8.7
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s3/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 529.2
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s3/rmappo/formation-32-0.05_1
seed: 3
timesteps_per_s: 3787.5
wall_time_s: 529.2
