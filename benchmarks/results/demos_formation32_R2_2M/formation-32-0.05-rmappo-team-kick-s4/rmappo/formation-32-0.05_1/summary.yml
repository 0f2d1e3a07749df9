algo: rmappo
best_mean_team_return: 0.0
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
final_mean_team_return: -0.4
final_metrics:
  agents_on_goal:
    mean: 0.01
    std: 0.09949874371066199
  collision:
    mean: 0.04
    std: 0.19595917942265428
  collisions:
    mean: 0.04
    std: 0.19595917942265428
  ep_length:
    mean: 123.68
    std: 21.33864100639963
  formation_loss:
    mean: 6.590513788538281
    std: 1.8675197589071721
  makespan:
    mean: 123.68
    std: 21.33864100639963
  mean_goal_distance:
    mean: 40.156666666666666
    std: 4.921484645014257
  mean_step_reward:
    mean: -0.06329545454545454
    std: 0.5025843721569181
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.02
    std: 0.13999999999999999
  train_maps_success:
    mean: 0.01
    std: 0.09949874371066199
  train_maps_team_return:
    mean: -0.1
    std: 1.7291616465790585
final_std_team_return: 1.9595917942265424
final_train_maps_team_return: -0.1
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s4/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 532.6
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s4/rmappo/formation-32-0.05_1
seed: 4
timesteps_per_s: 3763.4
wall_time_s: 532.6
