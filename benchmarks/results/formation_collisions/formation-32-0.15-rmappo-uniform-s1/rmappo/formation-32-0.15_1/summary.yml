algo: rmappo
best_mean_team_return: 56.03333333333334
commit: 998d103
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 45.156666666666666
final_metrics:
  agents_on_goal:
    mean: 0.97
    std: 0.8179853299418027
  collision:
    mean: 0.3
    std: 0.45825756949558394
  collisions:
    mean: 0.3
    std: 0.45825756949558394
  ep_length:
    mean: 98.07
    std: 45.16951516233044
  formation_loss:
    mean: 2.9423090397311995
    std: 1.4537727920180106
  makespan:
    mean: 98.07
    std: 45.16951516233044
  mean_goal_distance:
    mean: 12.143333333333333
    std: 17.180367024924443
  mean_step_reward:
    mean: 0.354523996668027
    std: 0.5536057003935024
  success:
    mean: 0.03
    std: 0.17058722109231983
final_std_team_return: 21.196721706695858
interrupted: null
model: /work/bench/formation_collisions_s1/formation-32-0.15-rmappo-uniform-s1/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: uniform
run_folder: /work/bench/formation_collisions_s1/formation-32-0.15-rmappo-uniform-s1/rmappo/formation-32-0.15_1
seed: 1
timesteps_per_s: 1323.5
wall_time_s: 1514.5
