algo: ppo
best_mean_team_return: 28.666666666666664
commit: ac9c1ac
discriminator_agent_accuracy: 0.99921875
discriminator_d_agent: 0.0035448250826448204
discriminator_d_expert: 0.9685329914093018
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00019392612157389524
discriminator_loss: 0.004081003786996006
discriminator_share_entropy: 0.9705096162176833
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 8.993333333333334
final_metrics:
  agents_on_goal:
    mean: 0.0
    std: 0.0
  collision:
    mean: 0.14
    std: 0.34698703145794946
  ep_length:
    mean: 113.11
    std: 37.27811556396058
  formation_loss:
    mean: 4.767435789934878
    std: 2.836620088461849
  makespan:
    mean: 113.11
    std: 37.27811556396058
  mean_goal_distance:
    mean: 49.606666666666676
    std: 5.210967067424029
  mean_step_reward:
    mean: 0.04002473555663183
    std: 0.17053641732305422
  success:
    mean: 0.0
    std: 0.0
final_std_team_return: 6.426158347808675
interrupted: null
model: /work/bench/formation_park/formation-32-0.15-ppo-edrd-s0/ppo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2001024
reward: edrd
run_folder: /work/bench/formation_park/formation-32-0.15-ppo-edrd-s0/ppo/formation-32-0.15_1
seed: 0
timesteps_per_s: 5345.3
wall_time_s: 374.4
