algo: rmappo
best_mean_team_return: 46.333333333333336
commit: af27558
discriminator_agent_accuracy: 0.96484375
discriminator_d_agent: 0.26730762124061586
discriminator_d_expert: 0.7236091613769531
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00013928258558735252
discriminator_loss: 0.009468855801969767
discriminator_share_entropy: 1.0852728978225454
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 38.460000000000015
final_metrics:
  agents_on_goal:
    mean: 0.39
    std: 0.6464518543557592
  collision:
    mean: 0.94
    std: 0.23748684174075835
  collisions:
    mean: 0.94
    std: 0.23748684174075835
  ep_length:
    mean: 59.49
    std: 27.056420679757327
  formation_loss:
    mean: 2.4026424375676756
    std: 0.9286573760035599
  makespan:
    mean: 59.49
    std: 27.056420679757327
  mean_goal_distance:
    mean: 12.14
    std: 17.962131771529172
  mean_step_reward:
    mean: 0.4452315836482136
    std: 0.7055012765784914
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 18.422255863794515
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-smooth25-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-smooth25-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1559.2
wall_time_s: 1285.6
