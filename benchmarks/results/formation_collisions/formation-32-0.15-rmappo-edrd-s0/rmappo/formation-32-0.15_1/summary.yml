algo: rmappo
best_mean_team_return: 43.400000000000006
commit: e744290
discriminator_agent_accuracy: 0.97578125
discriminator_d_agent: 0.035959032922983164
discriminator_d_expert: 0.9408998370170594
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00047208910109475255
discriminator_loss: 0.02567701302468777
discriminator_share_entropy: 0.9541913378638
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 27.240000000000006
final_metrics:
  agents_on_goal:
    mean: 0.12
    std: 0.35440090293338705
  collision:
    mean: 0.46
    std: 0.49839743177508444
  collisions:
    mean: 0.46
    std: 0.49839743177508444
  ep_length:
    mean: 92.31
    std: 42.91030062817085
  formation_loss:
    mean: 6.362862927459262
    std: 3.7497780590799348
  makespan:
    mean: 92.31
    std: 42.91030062817085
  mean_goal_distance:
    mean: 28.159999999999997
    std: 16.208809675948174
  mean_step_reward:
    mean: 0.152027253171505
    std: 0.655203906580481
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 16.672137768677953
interrupted: null
model: /work/bench/formation_collisions/formation-32-0.15-rmappo-edrd-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_collisions/formation-32-0.15-rmappo-edrd-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 775.9
wall_time_s: 2583.6
