algo: ppo
best_mean_team_return: 37.666666666666664
commit: f403974
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 33.32000000000001
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.09
    std: 0.2861817604250837
  ep_length:
    mean: 117.04
    std: 34.862564449563955
  formation_loss:
    mean: 4.93644651866187
    std: 2.314347921380712
  makespan:
    mean: 117.04
    std: 34.862564449563955
  mean_goal_distance:
    mean: 25.77999999999999
    std: 14.84798676963012
  mean_step_reward:
    mean: 0.1363663194444444
    std: 0.5623676774740943
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 16.853744720717447
interrupted: null
model: /work/bench/formation_park/formation-32-0.15-ppo-team-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2001024
reward: team
run_folder: /work/bench/formation_park/formation-32-0.15-ppo-team-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 3622.6
wall_time_s: 552.4
