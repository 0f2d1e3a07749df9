algo: rmappo
best_mean_team_return: 0.0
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
final_mean_team_return: 0.0
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.0
    std: 0.0
  collisions:
    mean: 0.0
    std: 0.0
  ep_length:
    mean: 128.0
    std: 0.0
  formation_loss:
    mean: 6.87557169042692
    std: 1.3707016259373048
  makespan:
    mean: 128.0
    std: 0.0
  mean_goal_distance:
    mean: 36.916666666666664
    std: 4.705404693895449
  mean_step_reward:
    mean: 0.0
    std: 0.0
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.02
    std: 0.13999999999999999
  train_maps_success:
    mean: 0.0
    std: 0.0
  train_maps_team_return:
    mean: -0.2
    std: 1.4000000000000001
final_std_team_return: 0.0
final_train_maps_team_return: -0.2
interrupted: null
model: /work/bench/demos_formation32_R2_600k/formation-32-0.05-rmappo-team-team-s4/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 600000
num_timesteps: 603648
process_wall_time_s: 160.1
reward: team
run_folder: /work/bench/demos_formation32_R2_600k/formation-32-0.05-rmappo-team-team-s4/rmappo/formation-32-0.05_1
seed: 4
timesteps_per_s: 3771.0
wall_time_s: 160.1
