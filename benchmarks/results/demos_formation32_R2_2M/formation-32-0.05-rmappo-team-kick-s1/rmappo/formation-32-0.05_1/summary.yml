algo: rmappo
best_mean_team_return: 10.0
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
final_mean_team_return: 7.8
final_metrics:
  agents_on_goal:
    mean: 2.68
    std: 0.8471127433818948
  collision:
    mean: 0.08
    std: 0.2712931993250107
  collisions:
    mean: 0.08
    std: 0.2712931993250107
  ep_length:
    mean: 75.25
    std: 15.370344823718172
  formation_loss:
    mean: 4.633797136197865
    std: 1.6937717387930125
  makespan:
    mean: 75.25
    std: 15.370344823718172
  mean_goal_distance:
    mean: 2.2433333333333336
    std: 6.3499527557297615
  mean_step_reward:
    mean: 0.10129158452411474
    std: 0.09473111144746793
  success:
    mean: 0.86
    std: 0.34698703145794946
  train_maps_collision:
    mean: 0.11
    std: 0.31288975694324034
  train_maps_success:
    mean: 0.83
    std: 0.375632799419859
  train_maps_team_return:
    mean: 7.2
    std: 6.49307323229917
final_std_team_return: 5.758472019555189
final_train_maps_team_return: 7.2
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s1/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 536.0
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s1/rmappo/formation-32-0.05_1
seed: 1
timesteps_per_s: 3739.9
wall_time_s: 536.0
