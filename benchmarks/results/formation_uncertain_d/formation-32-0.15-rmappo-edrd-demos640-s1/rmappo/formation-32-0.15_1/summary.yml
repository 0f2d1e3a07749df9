algo: rmappo
best_mean_team_return: 48.233333333333334
commit: 254baa6
discriminator_agent_accuracy: 0.68203125
discriminator_d_agent: 0.4138915657997131
discriminator_d_expert: 0.5709654331207275
discriminator_expert_accuracy: 0.7406250000000001
discriminator_grad_penalty: 0.003408468188717961
discriminator_loss: 0.41448351144790646
discriminator_share_entropy: 1.078396418183732
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 40.50000000000001
final_metrics:
  agents_on_goal:
    mean: 0.09
    std: 0.2861817604250837
  collision:
    mean: 0.93
    std: 0.25514701644346144
  collisions:
    mean: 0.93
    std: 0.25514701644346144
  ep_length:
    mean: 60.16
    std: 23.224435407561582
  formation_loss:
    mean: 2.008469761642792
    std: 3.295279178934267
  makespan:
    mean: 60.16
    std: 23.224435407561582
  mean_goal_distance:
    mean: 10.2
    std: 15.059437793844321
  mean_step_reward:
    mean: 0.6151369246931133
    std: 0.42465283017288263
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 14.73917682007151
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s1/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s1/rmappo/formation-32-0.15_1
seed: 1
timesteps_per_s: 1342.4
wall_time_s: 1493.2
