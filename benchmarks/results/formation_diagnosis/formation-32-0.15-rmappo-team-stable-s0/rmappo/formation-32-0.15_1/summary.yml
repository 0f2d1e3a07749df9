algo: rmappo
best_mean_team_return: 63.59999999999999
commit: b74a5e6
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 57.30333333333333
final_metrics:
  agents_on_goal:
    mean: 2.08
    std: 1.2859237924542806
  collision:
    mean: 0.24
    std: 0.4270831300812525
  collisions:
    mean: 0.24
    std: 0.4270831300812525
  ep_length:
    mean: 64.75
    std: 29.345655555805873
  formation_loss:
    mean: 2.435237651427116
    std: 1.2300630110232351
  makespan:
    mean: 64.75
    std: 29.345655555805873
  mean_goal_distance:
    mean: 6.496666666666666
    std: 14.915055406460205
  mean_step_reward:
    mean: 0.8344543765587331
    std: 0.5912185205447616
  success:
    mean: 0.62
    std: 0.48538644398046393
final_std_team_return: 21.534318604910116
interrupted: null
model: /work/bench/formation_rnn/formation-32-0.15-rmappo-team-stable-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_rnn/formation-32-0.15-rmappo-team-stable-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1526.9
wall_time_s: 1312.7
