algo: ppo
best_mean_team_return: 38.166666666666664
commit: f403974
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 36.86333333333333
final_metrics:
  agents_on_goal:
    mean: 0.03
    std: 0.1705872210923198
  collision:
    mean: 0.07
    std: 0.25514701644346144
  collisions:
    mean: 0.07
    std: 0.25514701644346144
  ep_length:
    mean: 120.35
    std: 28.159323500396816
  formation_loss:
    mean: 6.614123565940633
    std: 1.9875932560655631
  makespan:
    mean: 120.35
    std: 28.159323500396816
  mean_goal_distance:
    mean: 22.43666666666667
    std: 10.78493754167254
  mean_step_reward:
    mean: 0.2647052744708994
    std: 0.22374807485679676
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 12.59418693066148
interrupted: null
model: /work/bench/formation_stable/formation-32-0.15-ppo-team-stable-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_stable/formation-32-0.15-ppo-team-stable-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 13165.1
wall_time_s: 152.3
