algo: rmappo
best_mean_team_return: 54.733333333333334
commit: a37fd7e
discriminator_agent_accuracy: 0.7687499999999999
discriminator_d_agent: 0.29023372530937197
discriminator_d_expert: 0.7099413394927979
discriminator_expert_accuracy: 0.96953125
discriminator_grad_penalty: 0.0023034974932670594
discriminator_loss: 0.27685254216194155
discriminator_share_entropy: 0.9668408473131898
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 37.47
final_metrics:
  agents_on_goal:
    mean: 1.19
    std: 1.3761903938045783
  collision:
    mean: 0.53
    std: 0.49909918853871116
  collisions:
    mean: 0.53
    std: 0.49909918853871116
  ep_length:
    mean: 53.94
    std: 36.499813698154675
  formation_loss:
    mean: 2.405182143661208
    std: 3.4284317258988866
  makespan:
    mean: 53.94
    std: 36.499813698154675
  mean_goal_distance:
    mean: 20.63
    std: 22.199544289616995
  mean_step_reward:
    mean: 0.3186238021990038
    std: 1.006774865076458
  success:
    mean: 0.34
    std: 0.4737087712930804
final_std_team_return: 29.40888357849263
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1089.2
wall_time_s: 1840.3
