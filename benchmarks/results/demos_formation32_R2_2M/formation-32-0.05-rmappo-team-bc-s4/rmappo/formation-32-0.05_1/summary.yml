algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: -1.0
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
final_mean_team_return: -1.0
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.1
    std: 0.3
  collisions:
    mean: 0.1
    std: 0.3
  ep_length:
    mean: 116.74
    std: 34.188190943657716
  formation_loss:
    mean: 4.4338787538612054
    std: 1.5794021743910607
  makespan:
    mean: 116.74
    std: 34.188190943657716
  mean_goal_distance:
    mean: 43.75
    std: 4.472477563449095
  mean_step_reward:
    mean: -0.11485759409672454
    std: 0.4033490936705683
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.01
    std: 0.09949874371066199
  train_maps_success:
    mean: 0.0
    std: 0.0
  train_maps_team_return:
    mean: -0.1
    std: 0.9949874371066202
final_std_team_return: 3.0
final_train_maps_team_return: -0.1
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s4/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 456.9
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s4/rmappo/formation-32-0.05_1
seed: 4
timesteps_per_s: 4387.4
wall_time_s: 456.9
