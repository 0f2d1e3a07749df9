algo: rmappo
best_mean_team_return: 56.13333333333335
commit: 20ab7f6
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
  n_maps: 100000
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 48.94000000000001
final_metrics:
  agents_on_goal:
    mean: 1.3
    std: 1.2449899597988732
  collision:
    mean: 0.34
    std: 0.4737087712930804
  collisions:
    mean: 0.34
    std: 0.4737087712930804
  ep_length:
    mean: 79.42
    std: 41.00784802937116
  formation_loss:
    mean: 3.197305144438033
    std: 1.3108457445286068
  makespan:
    mean: 79.42
    std: 41.00784802937116
  mean_goal_distance:
    mean: 10.666666666666668
    std: 17.264864770844735
  mean_step_reward:
    mean: 0.5610199358422271
    std: 0.561705783107127
  success:
    mean: 0.3
    std: 0.45825756949558394
  train_maps_collision:
    mean: 0.28
    std: 0.4489988864128729
  train_maps_success:
    mean: 0.36
    std: 0.48000000000000004
  train_maps_team_return:
    mean: 51.646666666666675
    std: 21.859847513954286
final_std_team_return: 23.136521394155654
final_train_maps_team_return: 51.646666666666675
interrupted: null
model: /work/bench/formation_fresh_maps/formation-32-0.15-rmappo-team-fresh-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_fresh_maps/formation-32-0.15-rmappo-team-fresh-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1115.0
wall_time_s: 1797.7
