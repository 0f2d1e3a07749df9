algo: ppo
best_mean_team_return: 23.833333333333332
commit: f403974
discriminator_agent_accuracy: 0.98828125
discriminator_d_agent: 0.025840066745877265
discriminator_d_expert: 0.9646419167518616
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00029523000121116637
discriminator_loss: 0.013200912810862064
discriminator_share_entropy: 0.9849296952106378
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 13.67333333333333
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.08
    std: 0.2712931993250107
  collisions:
    mean: 0.08
    std: 0.2712931993250107
  ep_length:
    mean: 118.14
    std: 33.438606430292516
  formation_loss:
    mean: 5.7138764076963575
    std: 2.980338318903043
  makespan:
    mean: 118.14
    std: 33.438606430292516
  mean_goal_distance:
    mean: 45.526666666666664
    std: 8.775493654996787
  mean_step_reward:
    mean: -0.02862227182539683
    std: 0.5477221462939609
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 10.178078840767979
interrupted: null
model: /work/bench/formation_stable/formation-32-0.15-ppo-edrd-stable-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_stable/formation-32-0.15-ppo-edrd-stable-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 4377.8
wall_time_s: 457.9
