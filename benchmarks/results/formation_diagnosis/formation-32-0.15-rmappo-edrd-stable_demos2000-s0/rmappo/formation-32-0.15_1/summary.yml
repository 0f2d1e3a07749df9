algo: rmappo
best_mean_team_return: 45.53333333333334
commit: 89d856f
discriminator_agent_accuracy: 0.859375
discriminator_d_agent: 0.3256449580192566
discriminator_d_expert: 0.6528290033340454
discriminator_expert_accuracy: 0.9351562500000001
discriminator_grad_penalty: 0.0046958824619650836
discriminator_loss: 0.3223318099975586
discriminator_share_entropy: 1.03740744466356
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 34.04666666666667
final_metrics:
  agents_on_goal:
    mean: 0.26
    std: 0.6102458520956943
  collision:
    mean: 0.97
    std: 0.17058722109231983
  collisions:
    mean: 0.97
    std: 0.17058722109231983
  ep_length:
    mean: 48.95
    std: 23.495265480517556
  formation_loss:
    mean: 1.2446135953719522
    std: 1.1142235839770633
  makespan:
    mean: 48.95
    std: 23.495265480517556
  mean_goal_distance:
    mean: 16.453333333333333
    std: 21.198192795089344
  mean_step_reward:
    mean: 0.46795367029770313
    std: 0.616367767423852
  success:
    mean: 0.02
    std: 0.13999999999999999
final_std_team_return: 21.718656598520187
interrupted: null
model: /work/bench/formation_rnn2/formation-32-0.15-rmappo-edrd-stable_demos2000-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_rnn2/formation-32-0.15-rmappo-edrd-stable_demos2000-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1287.5
wall_time_s: 1556.9
