algo: rmappo
best_mean_team_return: 51.466666666666676
commit: eb1a8ab
discriminator_agent_accuracy: 0.8671875
discriminator_d_agent: 0.16853326857089998
discriminator_d_expert: 0.8455860376358032
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0001261035751667805
discriminator_loss: 0.12525582015514375
discriminator_share_entropy: 0.9103344290292764
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 38.29333333333334
final_metrics:
  agents_on_goal:
    mean: 0.76
    std: 1.257934815481311
  collision:
    mean: 0.45
    std: 0.4974937185533101
  collisions:
    mean: 0.45
    std: 0.4974937185533101
  ep_length:
    mean: 78.43
    std: 42.80870355430073
  formation_loss:
    mean: 4.09053432997398
    std: 3.684736719615713
  makespan:
    mean: 78.43
    std: 42.80870355430073
  mean_goal_distance:
    mean: 19.406666666666666
    std: 20.441601372364804
  mean_step_reward:
    mean: 0.3344038572412911
    std: 0.7048310874248503
  success:
    mean: 0.22
    std: 0.41424630354415964
final_std_team_return: 25.52707843317236
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100-s0/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100-s0/rmappo/formation-32-0.15_1
seed: 0
timesteps_per_s: 1172.0
wall_time_s: 1710.3
