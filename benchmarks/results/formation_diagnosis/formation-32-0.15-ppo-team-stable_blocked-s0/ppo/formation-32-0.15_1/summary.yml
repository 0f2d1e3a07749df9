algo: ppo
best_mean_team_return: 31.633333333333333
commit: f403974
env: formation-32-0.15
final_eval_env_kwargs:
  end_on_collision: false
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 17.58333333333333
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.0
    std: 0.0
  collisions:
    mean: 0.0
    std: 0.0
  ep_length:
    mean: 128.0
    std: 0.0
  formation_loss:
    mean: 5.7621560526922
    std: 3.387942396435
  makespan:
    mean: 128.0
    std: 0.0
  mean_goal_distance:
    mean: 42.41666666666667
    std: 10.579999474900218
  mean_step_reward:
    mean: 0.13736979166666663
    std: 0.08265624589765794
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 10.579999474900216
interrupted: null
model: /work/bench/formation_stable/formation-32-0.15-ppo-team-stable_blocked-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_stable/formation-32-0.15-ppo-team-stable_blocked-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 13334.7
wall_time_s: 150.3
