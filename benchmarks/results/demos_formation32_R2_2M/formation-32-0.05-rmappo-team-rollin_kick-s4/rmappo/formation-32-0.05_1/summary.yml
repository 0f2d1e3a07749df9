algo: rmappo
best_mean_team_return: -1.0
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
final_mean_team_return: -0.3
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.03
    std: 0.17058722109231983
  collisions:
    mean: 0.03
    std: 0.17058722109231983
  ep_length:
    mean: 124.47
    std: 20.11937126254198
  formation_loss:
    mean: 4.847625347135963
    std: 1.2804188235432246
  makespan:
    mean: 124.47
    std: 20.11937126254198
  mean_goal_distance:
    mean: 42.47999999999999
    std: 3.680374377092031
  mean_step_reward:
    mean: -0.06726190476190476
    std: 0.5131943197892449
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
    std: 1.4000000000000004
final_std_team_return: 1.7058722109231979
final_train_maps_team_return: -0.2
guide_timesteps: 601020
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-rollin_kick-s4/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 1399008
process_wall_time_s: 510.3
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-rollin_kick-s4/rmappo/formation-32-0.05_1
seed: 4
timesteps_per_s: 2741.8
wall_time_s: 510.3
