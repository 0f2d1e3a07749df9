algo: rmappo
best_mean_team_return: 68.73333333333332
commit: 254baa6
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 56.36
final_metrics:
  agents_on_goal:
    mean: 2.06
    std: 1.2232742946698423
  collision:
    mean: 0.22
    std: 0.41424630354415964
  collisions:
    mean: 0.22
    std: 0.41424630354415964
  ep_length:
    mean: 73.66
    std: 30.758159892945482
  formation_loss:
    mean: 3.8376747892404444
    std: 1.9906742447405619
  makespan:
    mean: 73.66
    std: 30.758159892945482
  mean_goal_distance:
    mean: 7.239999999999998
    std: 13.504244600207086
  mean_step_reward:
    mean: 0.7361508146623481
    std: 0.6073509815450927
  success:
    mean: 0.58
    std: 0.49355850717012273
final_std_team_return: 20.212189941276087
interrupted: null
model: /work/bench/formation_budget/formation-32-0.15-rmappo-team-n4m-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 4000000
num_timesteps: 4004352
reward: team
run_folder: /work/bench/formation_budget/formation-32-0.15-rmappo-team-n4m-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1254.2
wall_time_s: 3192.8
