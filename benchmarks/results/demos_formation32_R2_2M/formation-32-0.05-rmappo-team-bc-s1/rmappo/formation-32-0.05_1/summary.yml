algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 10.0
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
final_mean_team_return: 4.9
final_metrics:
  agents_on_goal:
    mean: 2.23
    std: 1.2950289572052045
  collision:
    mean: 0.24
    std: 0.4270831300812525
  collisions:
    mean: 0.24
    std: 0.4270831300812525
  ep_length:
    mean: 59.4
    std: 28.157059505566274
  formation_loss:
    mean: 2.419838705760884
    std: 1.279320752512843
  makespan:
    mean: 59.4
    std: 28.157059505566274
  mean_goal_distance:
    mean: 12.043333333333335
    std: 21.915933067570318
  mean_step_reward:
    mean: -0.39193871513013984
    std: 1.2574817134474747
  success:
    mean: 0.73
    std: 0.4439594576084623
  train_maps_collision:
    mean: 0.19
    std: 0.3923009049186606
  train_maps_success:
    mean: 0.81
    std: 0.39230090491866054
  train_maps_team_return:
    mean: 6.2
    std: 7.846018098373213
final_std_team_return: 8.543418519538887
final_train_maps_team_return: 6.2
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s1/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 530.5
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s1/rmappo/formation-32-0.05_1
seed: 1
timesteps_per_s: 3778.6
wall_time_s: 530.5
