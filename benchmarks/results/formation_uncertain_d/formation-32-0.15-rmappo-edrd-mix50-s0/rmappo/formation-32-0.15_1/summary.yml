algo: rmappo
best_mean_team_return: 44.566666666666684
commit: f73b71e
discriminator_agent_accuracy: 0.9671875
discriminator_d_agent: 0.04757709577679634
discriminator_d_expert: 0.9150816559791565
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.000850542343687266
discriminator_loss: 0.04052707925438881
discriminator_share_entropy: 1.0505724401182548
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 28.763333333333335
final_metrics:
  agents_on_goal:
    mean: 0.14
    std: 0.42473521163190603
  collision:
    mean: 0.98
    std: 0.13999999999999999
  collisions:
    mean: 0.98
    std: 0.13999999999999999
  ep_length:
    mean: 52.99
    std: 31.89811749931334
  formation_loss:
    mean: 2.202127113500399
    std: 1.0444458089455178
  makespan:
    mean: 52.99
    std: 31.89811749931334
  mean_goal_distance:
    mean: 21.43666666666667
    std: 22.390310156156584
  mean_step_reward:
    mean: 0.09660632013637127
    std: 1.0053482030195942
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 22.32175296780152
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-mix50-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-mix50-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1157.2
wall_time_s: 1732.2
