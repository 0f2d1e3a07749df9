algo: rmappo
best_mean_team_return: 10.0
commit: 3818b6b
env: formation-32-0.05
env_kwargs_resolved:
  collision_penalty: 10.0
  end_on_collision: true
  formation: null
  formation_coef: 0.5
  goal_reward: 10.0
  goals: null
  map_pool: train
  map_size: 32
  maps: null
  max_steps: null
  n_agents: 3
  n_maps: 100
  obstacle_density: 0.05
  park_on_goal: true
  render_mode: null
  reward_preset: R2
  seed: 0
  starts: null
  view_size: 9
exact_resume: true
final_eval_env_kwargs:
  map_pool: eval
  park_on_goal: true
  reward_preset: R2
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 6.0
final_metrics:
  agents_on_goal:
    mean: 2.41
    std: 1.132210227828737
  collision:
    mean: 0.16
    std: 0.36660605559646714
  collisions:
    mean: 0.16
    std: 0.36660605559646714
  ep_length:
    mean: 66.42
    std: 29.78562740651941
  formation_loss:
    mean: 3.495860848342468
    std: 1.8239787868327222
  makespan:
    mean: 66.42
    std: 29.78562740651941
  mean_goal_distance:
    mean: 9.23
    std: 19.78987928771225
  mean_step_reward:
    mean: -0.35132864639735184
    std: 1.2812820036197186
  success:
    mean: 0.76
    std: 0.4270831300812525
  train_maps_collision:
    mean: 0.14
    std: 0.34698703145794946
  train_maps_success:
    mean: 0.8
    std: 0.4
  train_maps_team_return:
    mean: 6.6
    std: 7.102112361825883
final_std_team_return: 7.483314773547883
final_train_maps_team_return: 6.6
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s0/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 554.4
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-kick-s0/rmappo/formation-32-0.05_1
seed: 0
timesteps_per_s: 3615.6
wall_time_s: 554.4
