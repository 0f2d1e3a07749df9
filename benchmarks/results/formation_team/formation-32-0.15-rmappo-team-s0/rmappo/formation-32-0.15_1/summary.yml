algo: rmappo
best_mean_team_return: 68.86666666666667
commit: 20ab7f6
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 56.10999999999999
final_metrics:
  agents_on_goal:
    mean: 2.06
    std: 1.2870120434556935
  collision:
    mean: 0.29
    std: 0.4537620521815371
  collisions:
    mean: 0.29
    std: 0.4537620521815371
  ep_length:
    mean: 62.04
    std: 26.26210958776922
  formation_loss:
    mean: 2.3264908131002695
    std: 1.2201155828792751
  makespan:
    mean: 62.04
    std: 26.26210958776922
  mean_goal_distance:
    mean: 7.096666666666665
    std: 14.996021324189812
  mean_step_reward:
    mean: 0.8228422224290654
    std: 0.7225404054800691
  success:
    mean: 0.61
    std: 0.4877499359302879
  train_maps_collision:
    mean: 0.17
    std: 0.375632799419859
  train_maps_success:
    mean: 0.77
    std: 0.4208325082500163
  train_maps_team_return:
    mean: 63.54
    std: 13.587966898857399
final_std_team_return: 21.861079316650603
final_train_maps_team_return: 63.54
interrupted: null
model: /work/bench/formation_team/formation-32-0.15-rmappo-team-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_team/formation-32-0.15-rmappo-team-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 813.4
wall_time_s: 2464.4
