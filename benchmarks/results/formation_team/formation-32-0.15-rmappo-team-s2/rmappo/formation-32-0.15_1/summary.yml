algo: rmappo
best_mean_team_return: 68.5
commit: b646459
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 56.5
final_metrics:
  agents_on_goal:
    mean: 1.95
    std: 1.3665650368716447
  collision:
    mean: 0.27
    std: 0.4439594576084623
  collisions:
    mean: 0.27
    std: 0.4439594576084623
  ep_length:
    mean: 64.27
    std: 25.6740549972146
  formation_loss:
    mean: 2.792720924903705
    std: 1.6926776160285386
  makespan:
    mean: 64.27
    std: 25.6740549972146
  mean_goal_distance:
    mean: 6.899999999999999
    std: 12.221338351879108
  mean_step_reward:
    mean: 0.9104324962743034
    std: 0.33366066562476054
  success:
    mean: 0.61
    std: 0.4877499359302879
final_std_team_return: 19.675393543995785
interrupted: null
model: /work/bench/formation_team/formation-32-0.15-rmappo-team-s2/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_team/formation-32-0.15-rmappo-team-s2/rmappo/formation-32-0.15_1
seed: 2
timesteps_per_s: 1159.8
wall_time_s: 1728.2
