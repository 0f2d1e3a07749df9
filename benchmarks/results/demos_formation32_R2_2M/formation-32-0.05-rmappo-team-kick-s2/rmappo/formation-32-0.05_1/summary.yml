algo: rmappo
best_mean_team_return: 9.0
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
final_mean_team_return: 6.3
final_metrics:
  agents_on_goal:
    mean: 2.57
    std: 0.8515280382935139
  collision:
    mean: 0.11
    std: 0.31288975694324034
  collisions:
    mean: 0.11
    std: 0.31288975694324034
  ep_length:
    mean: 84.93
    std: 25.977395943396633
  formation_loss:
    mean: 4.885407807911312
    std: 2.036816499901214
  makespan:
    mean: 84.93
    std: 25.977395943396633
  mean_goal_distance:
    mean: 4.3933333333333335
    std: 12.581501411905409
  mean_step_reward:
    mean: -0.013260551448584547
    std: 0.44524965875483213
  success:
    mean: 0.74
    std: 0.4386342439892262
  train_maps_collision:
    mean: 0.11
    std: 0.31288975694324034
  train_maps_success:
    mean: 0.73
    std: 0.4439594576084623
  train_maps_team_return:
    mean: 6.2
    std: 6.749814812274481
final_std_team_return: 6.731270311018566
final_train_maps_team_return: 6.2
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s2/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 529.6
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s2/rmappo/formation-32-0.05_1
seed: 2
timesteps_per_s: 3784.6
wall_time_s: 529.6
