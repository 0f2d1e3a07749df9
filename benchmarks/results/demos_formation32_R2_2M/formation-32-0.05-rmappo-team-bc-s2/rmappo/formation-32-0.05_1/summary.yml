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
final_mean_team_return: 6.8
final_metrics:
  agents_on_goal:
    mean: 2.62
    std: 0.8806815542521599
  collision:
    mean: 0.12
    std: 0.3249615361854384
  collisions:
    mean: 0.12
    std: 0.3249615361854384
  ep_length:
    mean: 72.29
    std: 22.250975259525145
  formation_loss:
    mean: 5.437086771328379
    std: 1.9573392085907764
  makespan:
    mean: 72.29
    std: 22.250975259525145
  mean_goal_distance:
    mean: 4.406666666666666
    std: 11.907941327814251
  mean_step_reward:
    mean: 0.03298303326155901
    std: 0.37111342416120846
  success:
    mean: 0.8
    std: 0.4
  train_maps_collision:
    mean: 0.11
    std: 0.31288975694324034
  train_maps_success:
    mean: 0.87
    std: 0.33630343441600474
  train_maps_team_return:
    mean: 7.6
    std: 6.343500610861484
final_std_team_return: 6.764613810115105
final_train_maps_team_return: 7.6
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s2/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 514.2
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s2/rmappo/formation-32-0.05_1
seed: 2
timesteps_per_s: 3898.5
wall_time_s: 514.2
