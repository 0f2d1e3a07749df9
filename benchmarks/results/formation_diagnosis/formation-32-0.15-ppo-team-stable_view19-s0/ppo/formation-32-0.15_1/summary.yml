algo: ppo
best_mean_team_return: 44.56666666666666
commit: f403974
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
  view_size: 19
final_eval_episodes: 100
final_mean_team_return: 31.07333333333333
final_metrics:
  agents_on_goal:
    mean: 0.07
    std: 0.2551470164434615
  collision:
    mean: 0.2
    std: 0.4
  collisions:
    mean: 0.2
    std: 0.4
  ep_length:
    mean: 108.07
    std: 41.337212049193646
  formation_loss:
    mean: 5.557783424592682
    std: 2.4320514741817325
  makespan:
    mean: 108.07
    std: 41.337212049193646
  mean_goal_distance:
    mean: 26.92666666666667
    std: 13.814773090990512
  mean_step_reward:
    mean: 0.18884576123254404
    std: 0.43181837552697566
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 16.03978248674908
interrupted: null
model: /work/bench/formation_view/formation-32-0.15-ppo-team-stable_view19-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: team
run_folder: /work/bench/formation_view/formation-32-0.15-ppo-team-stable_view19-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 12596.0
wall_time_s: 159.1
