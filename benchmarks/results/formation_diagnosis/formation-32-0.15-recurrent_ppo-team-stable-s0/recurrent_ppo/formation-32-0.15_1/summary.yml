algo: recurrent_ppo
best_mean_team_return: 54.63333333333334
commit: 4b10c57
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 42.903333333333315
final_metrics:
  agents_on_goal:
    mean: 0.12
    std: 0.3249615361854384
  collision:
    mean: 0.24
    std: 0.4270831300812525
  collisions:
    mean: 0.24
    std: 0.4270831300812525
  ep_length:
    mean: 103.73
    std: 44.50816891313323
  formation_loss:
    mean: 3.6700321268677283
    std: 1.6634189331848588
  makespan:
    mean: 103.73
    std: 44.50816891313323
  mean_goal_distance:
    mean: 14.696666666666667
    std: 16.035453428782944
  mean_step_reward:
    mean: 0.2621215167984945
    std: 0.5901711463170751
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 19.700214042830428
interrupted: null
model: /work/bench/formation_rnn2/formation-32-0.15-recurrent_ppo-team-stable-s0/recurrent_ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_rnn2/formation-32-0.15-recurrent_ppo-team-stable-s0/recurrent_ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 2241.7
wall_time_s: 894.2
