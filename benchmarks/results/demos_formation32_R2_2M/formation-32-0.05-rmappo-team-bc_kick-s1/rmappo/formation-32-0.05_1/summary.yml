algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 8.0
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
final_mean_team_return: 1.6
final_metrics:
  agents_on_goal:
    mean: 1.78
    std: 1.46
  collision:
    mean: 0.42
    std: 0.49355850717012273
  collisions:
    mean: 0.42
    std: 0.49355850717012273
  ep_length:
    mean: 45.97
    std: 24.04847396405851
  formation_loss:
    mean: 0.5571647873950789
    std: 0.31677640619852504
  makespan:
    mean: 45.97
    std: 24.04847396405851
  mean_goal_distance:
    mean: 17.15
    std: 22.66423393807962
  mean_step_reward:
    mean: -0.5344040028855557
    std: 1.317341359425979
  success:
    mean: 0.58
    std: 0.49355850717012273
  train_maps_collision:
    mean: 0.19
    std: 0.3923009049186606
  train_maps_success:
    mean: 0.8
    std: 0.4
  train_maps_team_return:
    mean: 6.1
    std: 7.860661549767934
final_std_team_return: 9.871170143402452
final_train_maps_team_return: 6.1
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s1/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 732.7
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s1/rmappo/formation-32-0.05_1
seed: 1
timesteps_per_s: 2735.8
wall_time_s: 732.7
