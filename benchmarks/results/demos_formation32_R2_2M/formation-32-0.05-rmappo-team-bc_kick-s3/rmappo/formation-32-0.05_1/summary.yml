algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 0.0
commit: 2bea6e4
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
final_mean_team_return: -1.1
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.11
    std: 0.31288975694324034
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 114.78
    std: 37.65676034923876
  formation_loss:
    mean: 4.847797526256536
    std: 1.9238505109169663
  makespan:
    mean: 114.78
    std: 37.65676034923876
  mean_goal_distance:
    mean: 45.09000000000001
    std: 4.419616624902109
  mean_step_reward:
    mean: -0.2792407489311514
    std: 1.0156489928664973
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.06
    std: 0.23748684174075832
  train_maps_success:
    mean: 0.0
    std: 0.0
  train_maps_team_return:
    mean: -0.6
    std: 2.374868417407584
final_std_team_return: 3.1288975694324037
final_train_maps_team_return: -0.6
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s3/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 509.2
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s3/rmappo/formation-32-0.05_1
seed: 3
timesteps_per_s: 3936.6
wall_time_s: 509.2
