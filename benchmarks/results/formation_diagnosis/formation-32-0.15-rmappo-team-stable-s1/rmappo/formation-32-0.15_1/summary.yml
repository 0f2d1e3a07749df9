algo: rmappo
best_mean_team_return: 55.833333333333336
commit: 4b10c57
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 55.23000000000001
final_metrics:
  agents_on_goal:
    mean: 2.0
    std: 1.224744871391589
  collision:
    mean: 0.21
    std: 0.4073082370883261
  collisions:
    mean: 0.21
    std: 0.4073082370883261
  ep_length:
    mean: 72.68
    std: 35.63786750073579
  formation_loss:
    mean: 3.1241674378009288
    std: 1.3440557907047126
  makespan:
    mean: 72.68
    std: 35.63786750073579
  mean_goal_distance:
    mean: 8.07
    std: 16.09335922395045
  mean_step_reward:
    mean: 0.707691211471985
    std: 0.701929402874714
  success:
    mean: 0.54
    std: 0.49839743177508444
final_std_team_return: 22.3927416315595
interrupted: null
model: /work/bench/formation_rnn/formation-32-0.15-rmappo-team-stable-s1/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_rnn/formation-32-0.15-rmappo-team-stable-s1/rmappo/formation-32-0.15_1
seed: 1
timesteps_per_s: 1602.1
wall_time_s: 1251.1
