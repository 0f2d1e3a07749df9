algo: rmappo
best_mean_team_return: 70.0
commit: 2ebf2ce
env: formation-32-0.15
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
  obstacle_density: 0.15
  park_on_goal: true
  render_mode: null
  reward_preset: R0
  seed: 0
  starts: null
  view_size: 9
exact_resume: true
final_eval_env_kwargs:
  map_pool: eval
  park_on_goal: true
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 50.156666666666666
final_metrics:
  agents_on_goal:
    mean: 1.84
    std: 1.3469966592386189
  collision:
    mean: 0.36
    std: 0.48000000000000004
  collisions:
    mean: 0.36
    std: 0.48000000000000004
  ep_length:
    mean: 59.22
    std: 31.43265181304307
  formation_loss:
    mean: 2.3312978008039273
    std: 1.058031671968459
  makespan:
    mean: 59.22
    std: 31.43265181304307
  mean_goal_distance:
    mean: 11.449999999999998
    std: 18.798485459088337
  mean_step_reward:
    mean: 0.5571339935181873
    std: 1.2011934776921247
  success:
    mean: 0.52
    std: 0.4995998398718718
  train_maps_collision:
    mean: 0.13
    std: 0.33630343441600474
  train_maps_success:
    mean: 0.78
    std: 0.41424630354415964
  train_maps_team_return:
    mean: 63.62666666666667
    std: 14.405653211307165
final_std_team_return: 26.291758531271103
final_train_maps_team_return: 63.62666666666667
interrupted: null
model: /work/bench/demos_formation32_2M/formation-32-0.15-rmappo-team-kick-s1/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 674.1
reward: team
run_folder: /work/bench/demos_formation32_2M/formation-32-0.15-rmappo-team-kick-s1/rmappo/formation-32-0.15_1
seed: 1
timesteps_per_s: 2973.6
wall_time_s: 674.1
