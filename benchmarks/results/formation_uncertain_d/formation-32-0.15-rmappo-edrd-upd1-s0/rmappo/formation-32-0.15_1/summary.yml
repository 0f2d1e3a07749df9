algo: rmappo
best_mean_team_return: 48.933333333333344
commit: eb1a8ab
discriminator_agent_accuracy: 0.890625
discriminator_d_agent: 0.2113119512796402
discriminator_d_expert: 0.7916644811630249
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0028235046193003654
discriminator_loss: 0.15861207246780396
discriminator_share_entropy: 0.8684576989901318
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 36.596666666666664
final_metrics:
  agents_on_goal:
    mean: 0.12
    std: 0.354400902933387
  collision:
    mean: 0.77
    std: 0.4208325082500164
  collisions:
    mean: 0.77
    std: 0.4208325082500164
  ep_length:
    mean: 71.9
    std: 40.73143748997818
  formation_loss:
    mean: 3.180476673402755
    std: 1.9180301832628737
  makespan:
    mean: 71.9
    std: 40.73143748997818
  mean_goal_distance:
    mean: 15.703333333333335
    std: 19.283492940854877
  mean_step_reward:
    mean: 0.32089911977217034
    std: 0.6820882045786882
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 20.858214209274966
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-upd1-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-upd1-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1155.5
wall_time_s: 1734.7
