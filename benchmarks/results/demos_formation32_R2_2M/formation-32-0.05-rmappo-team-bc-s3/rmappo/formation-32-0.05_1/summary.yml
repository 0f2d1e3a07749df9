algo: rmappo
bc_val_accuracy: 1.0
best_mean_team_return: 0.0
commit: a1e7b8a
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
final_mean_team_return: -0.4
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.04
    std: 0.19595917942265426
  collisions:
    mean: 0.04
    std: 0.19595917942265426
  ep_length:
    mean: 123.29
    std: 23.080855703374606
  formation_loss:
    mean: 5.0361351310480345
    std: 1.349779335213646
  makespan:
    mean: 123.29
    std: 23.080855703374606
  mean_goal_distance:
    mean: 46.28666666666666
    std: 2.8732559927719636
  mean_step_reward:
    mean: -0.04138888888888889
    std: 0.20747954681288233
  success:
    mean: 0.0
    std: 0.0
  train_maps_collision:
    mean: 0.03
    std: 0.1705872210923198
  train_maps_success:
    mean: 0.0
    std: 0.0
  train_maps_team_return:
    mean: -0.3
    std: 1.7058722109231979
final_std_team_return: 1.9595917942265424
final_train_maps_team_return: -0.3
interrupted: null
model: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s3/rmappo/formation-32-0.05_1/formation-32-0.05.zip
n_timesteps: 2000000
num_timesteps: 2004480
process_wall_time_s: 450.4
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s3/rmappo/formation-32-0.05_1
seed: 3
timesteps_per_s: 4450.2
wall_time_s: 450.4
