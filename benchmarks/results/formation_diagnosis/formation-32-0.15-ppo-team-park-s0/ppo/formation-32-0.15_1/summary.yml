algo: ppo
best_mean_team_return: 41.533333333333346
commit: f403974
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
  park_on_goal: true
final_eval_episodes: 100
final_mean_team_return: 36.27333333333333
final_metrics:
  agents_on_goal:
    mean: 0.21
    std: 0.431161222746202
  collision:
    mean: 0.03
    std: 0.17058722109231983
  ep_length:
    mean: 124.51
    std: 19.861769810366848
  formation_loss:
    mean: 6.103092700628443
    std: 2.1333526542440526
  makespan:
    mean: 124.51
    std: 19.861769810366848
  mean_goal_distance:
    mean: 23.426666666666666
    std: 13.052635323523326
  mean_step_reward:
    mean: 0.26743402777777775
    std: 0.19711997328079922
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 13.84287863447805
interrupted: null
model: /work/bench/formation_park/formation-32-0.15-ppo-team-park-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2001024
reward: team
run_folder: /work/bench/formation_park/formation-32-0.15-ppo-team-park-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 3655.7
wall_time_s: 547.4
