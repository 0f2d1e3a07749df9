algo: rmappo
best_mean_team_return: 44.23333333333334
commit: a37fd7e
discriminator_agent_accuracy: 0.86171875
discriminator_d_agent: 0.18197976350784303
discriminator_d_expert: 0.7947404384613037
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00013687371974810958
discriminator_loss: 0.14897474944591524
discriminator_share_entropy: 0.8249643821694965
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 33.580000000000005
final_metrics:
  agents_on_goal:
    mean: 0.21
    std: 0.4073082370883261
  collision:
    mean: 0.97
    std: 0.17058722109231983
  collisions:
    mean: 0.97
    std: 0.17058722109231983
  ep_length:
    mean: 52.38
    std: 25.526370678182985
  formation_loss:
    mean: 1.78031667586729
    std: 0.9030416570534152
  makespan:
    mean: 52.38
    std: 25.526370678182985
  mean_goal_distance:
    mean: 16.72
    std: 19.369432963650056
  mean_step_reward:
    mean: 0.3343312693369178
    std: 0.9599042762188699
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 19.535871279947223
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100-s1/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100-s1/rmappo/formation-32-0.15_1
seed: 1
timesteps_per_s: 1110.7
wall_time_s: 1804.7
