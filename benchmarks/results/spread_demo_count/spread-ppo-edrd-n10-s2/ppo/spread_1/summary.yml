algo: ppo
best_mean_team_return: -47.950303125192775
commit: c60517b
discriminator_agent_accuracy: 0.9671875
discriminator_d_agent: 0.046963637322187425
discriminator_d_expert: 0.9284834861755371
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.00027961460291408007
discriminator_loss: 0.02898797355592251
discriminator_share_entropy: 1.0806415219360852
env: spread
final_eval_episodes: 100
final_mean_team_return: -86.32798922211349
final_metrics:
  collisions:
    mean: 0.0
    std: 0.0
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.01
    std: 0.09949874371066199
final_std_team_return: 25.704702139242745
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s2/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s2/ppo/spread_1
seed: 2
timesteps_per_s: 3338.5
wall_time_s: 600.0
