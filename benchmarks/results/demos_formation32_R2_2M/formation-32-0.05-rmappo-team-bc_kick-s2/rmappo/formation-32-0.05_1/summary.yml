algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: -2.0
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
final_mean_team_return: -1.8
final_metrics:
  agents_on_goal:
    mean: 1.68
    std: 1.2874781551544863
  collision:
    mean: 0.59
    std: 0.4918333050943175
  collisions:
    mean: 0.59
    std: 0.4918333050943175
  ep_length:
    mean: 52.67
    std: 16.543309826029375
  formation_loss:
    mean: 0.8615844379035421
    std: 0.40522443936591734
  makespan:
    mean: 52.67
    std: 16.543309826029375
  mean_goal_distance:
    mean: 10.059999999999999
    std: 16.48901182943087
  mean_step_reward:
    mean: -0.1660254596240471
    std: 0.6018749827869148
  success:
    mean: 0.41
    std: 0.4918333050943175
  train_maps_collision:
    mean: 0.52
    std: 0.4995998398718718
  train_maps_success:
    mean: 0.48
    std: 0.4995998398718718
  train_maps_team_return:
    mean: -0.4
    std: 9.991996797437437
final_std_team_return: 9.836666101886351
final_train_maps_team_return: -0.4
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s2/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 640.7
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s2/rmappo/formation-32-0.05_1
seed: 2
timesteps_per_s: 3128.7
wall_time_s: 640.7
