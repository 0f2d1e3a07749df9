algo: rmappo
best_mean_team_return: null
commit: a9a1927
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 46.99333333333333
final_metrics:
  agents_on_goal:
    mean: 1.65
    std: 1.4239030865898143
  collision:
    mean: 0.48
    std: 0.4995998398718718
  collisions:
    mean: 0.48
    std: 0.4995998398718718
  ep_length:
    mean: 50.17
    std: 22.650410592304947
  formation_loss:
    mean: 1.8560310717087116
    std: 0.9077900362486785
  makespan:
    mean: 50.17
    std: 22.650410592304947
  mean_goal_distance:
    mean: 13.306666666666667
    std: 20.785394444710985
  mean_step_reward:
    mean: 0.5594874445057197
    std: 1.0601356986636792
  success:
    mean: 0.51
    std: 0.4998999899979995
final_std_team_return: 28.372403650182495
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s1/rmappo/formation-32-0.15_2/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s1/rmappo/formation-32-0.15_2
seed: 1
timesteps_per_s: 0.0
wall_time_s: 0.0
