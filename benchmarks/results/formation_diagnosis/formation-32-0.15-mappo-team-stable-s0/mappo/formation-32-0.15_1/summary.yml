algo: mappo
best_mean_team_return: 36.40000000000001
commit: 4b10c57
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 28.676666666666673
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.33
    std: 0.47021271782034985
  collisions:
    mean: 0.33
    std: 0.47021271782034985
  ep_length:
    mean: 93.5
    std: 50.358812535642656
  formation_loss:
    mean: 3.7905192678604878
    std: 2.5897781402420694
  makespan:
    mean: 93.5
    std: 50.358812535642656
  mean_goal_distance:
    mean: 28.02333333333333
    std: 15.433819646765635
  mean_step_reward:
    mean: 0.10619610475043408
    std: 0.6235617672516135
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 18.926844838893665
interrupted: null
model: /work/bench/formation_rnn/formation-32-0.15-mappo-team-stable-s0/mappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_rnn/formation-32-0.15-mappo-team-stable-s0/mappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 13250.8
wall_time_s: 151.3
