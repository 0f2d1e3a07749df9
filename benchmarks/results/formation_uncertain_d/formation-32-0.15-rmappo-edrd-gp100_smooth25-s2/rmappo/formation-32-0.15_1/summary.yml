algo: rmappo
best_mean_team_return: 45.333333333333336
commit: 168828d
discriminator_agent_accuracy: 0.86484375
discriminator_d_agent: 0.31959801316261294
discriminator_d_expert: 0.6813766837120055
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 5.3529116848949335e-05
discriminator_loss: 0.03359220996499061
discriminator_share_entropy: 1.0744800459473611
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_eval_maps: each
final_mean_team_return: 35.01666666666667
final_metrics:
  agents_on_goal:
    mean: 0.01
    std: 0.09949874371066199
  collision:
    mean: 1.0
    std: 0.0
  collisions:
    mean: 1.0
    std: 0.0
  ep_length:
    mean: 50.21
    std: 18.55871493396027
  formation_loss:
    mean: 1.917497428877337
    std: 0.9463431470005692
  makespan:
    mean: 50.21
    std: 18.55871493396027
  mean_goal_distance:
    mean: 14.990000000000002
    std: 17.529686249331448
  mean_step_reward:
    mean: 0.5078574260486297
    std: 0.6525962432133643
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 17.533990798826526
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s2/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s2/rmappo/formation-32-0.15_1
seed: 2
timesteps_per_s: 1082.7
wall_time_s: 1851.4
