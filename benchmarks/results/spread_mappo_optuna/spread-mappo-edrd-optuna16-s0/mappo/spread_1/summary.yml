algo: mappo
best_mean_team_return: -17.808519923577567
commit: 117cd4f
discriminator_agent_accuracy: 0.4017578125000001
discriminator_d_agent: 0.47838430255651476
discriminator_d_expert: 0.5213033676147462
discriminator_expert_accuracy: 0.9832031250000001
discriminator_grad_penalty: 0.0003089023331995122
discriminator_loss: 0.11212945878505705
discriminator_share_entropy: 1.0975452784086783
env: spread
final_eval_episodes: 100
final_mean_team_return: -17.629899810765927
final_metrics:
  collisions:
    mean: 0.1
    std: 0.3
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 2.14
    std: 0.8720091742636655
final_std_team_return: 6.183934720624034
interrupted: null
model: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s0/mappo/spread_1/spread.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/spread_mappo_optuna/spread-mappo-edrd-optuna16-s0/mappo/spread_1
seed: 0
timesteps_per_s: 3393.9
wall_time_s: 1473.6
