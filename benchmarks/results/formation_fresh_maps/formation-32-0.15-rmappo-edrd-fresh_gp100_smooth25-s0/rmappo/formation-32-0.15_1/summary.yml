algo: rmappo
best_mean_team_return: 47.89999999999999
commit: 20ab7f6
discriminator_agent_accuracy: 0.83515625
discriminator_d_agent: 0.3313042879104614
discriminator_d_expert: 0.6719379544258117
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 3.0386393700609918e-05
discriminator_loss: 0.0363017588853836
discriminator_share_entropy: 1.0697692582383993
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
  n_maps: 100000
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 37.49
final_metrics:
  agents_on_goal:
    mean: 0.22
    std: 0.46
  collision:
    mean: 0.9
    std: 0.3
  collisions:
    mean: 0.9
    std: 0.3
  ep_length:
    mean: 59.01
    std: 30.0634312745568
  formation_loss:
    mean: 1.7771253826448905
    std: 0.9003068677124431
  makespan:
    mean: 59.01
    std: 30.0634312745568
  mean_goal_distance:
    mean: 13.516666666666667
    std: 17.99557816057415
  mean_step_reward:
    mean: 0.509664892542969
    std: 0.5317848107820545
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.95
    std: 0.21794494717703375
  train_maps_success:
    mean: 0.0
    std: 0.0
  train_maps_team_return:
    mean: 38.486666666666665
    std: 17.831583714795997
final_std_team_return: 18.747589771013825
final_train_maps_team_return: 38.486666666666665
interrupted: null
model: /work/bench/formation_fresh_maps/formation-32-0.15-rmappo-edrd-fresh_gp100_smooth25-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_fresh_maps/formation-32-0.15-rmappo-edrd-fresh_gp100_smooth25-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1175.8
wall_time_s: 1704.8
