algo: rmappo
best_mean_team_return: 0.0
commit: 2ebf2ce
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
final_mean_team_return: -0.6
final_metrics:
  agents_on_goal:
    mean: 0.02
    std: 0.19899748742132398
  collision:
    mean: 0.06
    std: 0.23748684174075835
  collisions:
    mean: 0.06
    std: 0.23748684174075835
  ep_length:
    mean: 122.3
    std: 23.001086930838724
  formation_loss:
    mean: 9.28798227382427
    std: 2.318893911038165
  makespan:
    mean: 122.3
    std: 23.001086930838724
  mean_goal_distance:
    mean: 33.3
    std: 7.199459856282429
  mean_step_reward:
    mean: -0.06512056842939196
    std: 0.5014292423233355
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.04
    std: 0.19595917942265428
  train_maps_success:
    mean: 0.0
    std: 0.0
  train_maps_team_return:
    mean: -0.4
    std: 1.9595917942265424
final_std_team_return: 2.374868417407584
final_train_maps_team_return: -0.4
interrupted: null
model: /work/bench/demos_formation32_R2_600k/formation-32-0.05-rmappo-team-team-s2/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 600000
num_timesteps: 603648
process_wall_time_s: 154.9
reward: team
run_folder: /work/bench/demos_formation32_R2_600k/formation-32-0.05-rmappo-team-team-s2/rmappo/formation-32-0.05_1
seed: 2
timesteps_per_s: 3896.7
wall_time_s: 154.9
