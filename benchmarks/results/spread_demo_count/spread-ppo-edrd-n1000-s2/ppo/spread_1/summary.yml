algo: ppo
best_mean_team_return: -37.73784822859836
commit: c60517b
discriminator_agent_accuracy: 0.7109375
discriminator_d_agent: 0.49709926843643193
discriminator_d_expert: 0.5011035323143005
discriminator_expert_accuracy: 0.6296875000000001
discriminator_grad_penalty: 0.00023740173201076682
discriminator_loss: 0.49841399788856505
discriminator_share_entropy: 1.098575427989125
env: spread
final_eval_episodes: 100
final_mean_team_return: -35.07864432517316
final_metrics:
  collisions:
    mean: 0.11
    std: 0.34336569426778796
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.15
    std: 0.3570714214271425
final_std_team_return: 9.990730955048223
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s2/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s2/ppo/spread_1
seed: 2
timesteps_per_s: 2462.2
wall_time_s: 813.5
