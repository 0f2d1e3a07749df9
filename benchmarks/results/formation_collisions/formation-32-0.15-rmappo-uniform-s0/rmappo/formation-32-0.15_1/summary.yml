algo: rmappo
best_mean_team_return: 62.93333333333334
commit: 998d103
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 55.95333333333334
final_metrics:
  agents_on_goal:
    mean: 2.12
    std: 1.2671227249165724
  collision:
    mean: 0.22
    std: 0.41424630354415964
  collisions:
    mean: 0.22
    std: 0.41424630354415964
  ep_length:
    mean: 63.43
    std: 30.886649219363367
  formation_loss:
    mean: 2.1589958293436537
    std: 1.142650336899466
  makespan:
    mean: 63.43
    std: 30.886649219363367
  mean_goal_distance:
    mean: 8.246666666666668
    std: 16.59963988899893
  mean_step_reward:
    mean: 0.7552181666446596
    std: 0.786174535072139
  success:
    mean: 0.64
    std: 0.48
final_std_team_return: 23.713147782986923
interrupted: null
model: /work/bench/formation_collisions/formation-32-0.15-rmappo-uniform-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: uniform
run_folder: /work/bench/formation_collisions/formation-32-0.15-rmappo-uniform-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 746.1
wall_time_s: 2686.6
