algo: ppo
best_mean_team_return: 39.30000000000002
commit: ac9c1ac
discriminator_agent_accuracy: 0.8789062499999999
discriminator_d_agent: 0.11909570097923279
discriminator_d_expert: 0.9127987742424011
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0005716488347388805
discriminator_loss: 0.10154980570077896
discriminator_share_entropy: 0.7750045184119685
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
  park_on_goal: true
final_eval_episodes: 100
final_mean_team_return: 18.21666666666666
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.39
    std: 0.4877499359302879
  ep_length:
    mean: 88.08
    std: 52.48346025177837
  formation_loss:
    mean: 3.092384450823774
    std: 3.5014127392386776
  makespan:
    mean: 88.08
    std: 52.48346025177837
  mean_goal_distance:
    mean: 37.883333333333326
    std: 17.817305881891595
  mean_step_reward:
    mean: -0.03304625151415865
    std: 0.6325872258226959
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 19.928782925429463
interrupted: null
model: /work/bench/formation_park/formation-32-0.15-ppo-edrd-park-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2001024
reward: edrd
run_folder: /work/bench/formation_park/formation-32-0.15-ppo-edrd-park-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 5291.0
wall_time_s: 378.2
