algo: rmappo
best_mean_team_return: 59.06666666666668
commit: e7f5c02
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 48.02333333333333
final_metrics:
  agents_on_goal:
    mean: 1.53
    std: 1.2037856952132302
  collision:
    mean: 0.23
    std: 0.4208325082500163
  collisions:
    mean: 0.23
    std: 0.4208325082500163
  ep_length:
    mean: 84.87
    std: 45.676833296541034
  formation_loss:
    mean: 3.6370373250543695
    std: 1.8137839351482827
  makespan:
    mean: 84.87
    std: 45.676833296541034
  mean_goal_distance:
    mean: 12.476666666666667
    std: 18.814194109767232
  mean_step_reward:
    mean: 0.4115441712072886
    std: 0.8100875096372026
  success:
    mean: 0.28
    std: 0.4489988864128729
final_std_team_return: 24.663074287957965
interrupted: null
model: /work/bench/formation_chunks/formation-32-0.15-rmappo-team-chunk16-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_chunks/formation-32-0.15-rmappo-team-chunk16-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1666.6
wall_time_s: 1202.7
