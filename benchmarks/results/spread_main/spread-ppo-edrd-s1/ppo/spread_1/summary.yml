algo: ppo
best_mean_team_return: -20.816546612134285
commit: 7962aab
discriminator_agent_accuracy: 0.8132812500000001
discriminator_d_agent: 0.4975796103477478
discriminator_d_expert: 0.5007176518440246
discriminator_expert_accuracy: 0.58046875
discriminator_grad_penalty: 0.0001439362153178081
discriminator_loss: 0.49832322597503664
discriminator_share_entropy: 1.0985965512873856
env: spread
final_eval_episodes: 100
final_mean_team_return: -21.587834936333778
final_metrics:
  collisions:
    mean: 0.21
    std: 0.4537620521815372
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 1.09
    std: 0.8011866199581719
final_std_team_return: 7.302268682284017
interrupted: null
model: /work/bench/spread_main/spread-ppo-edrd-s1/ppo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_main/spread-ppo-edrd-s1/ppo/spread_1
seed: 1
timesteps_per_s: 2174.3
wall_time_s: 2300.1
