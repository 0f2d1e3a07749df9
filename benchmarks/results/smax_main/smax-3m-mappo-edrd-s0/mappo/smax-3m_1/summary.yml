algo: mappo
best_mean_team_return: 2.0000001050531866
commit: 1b15444
discriminator_agent_accuracy: 0.9796875
discriminator_d_agent: 0.031325960904359816
discriminator_d_expert: 0.9558602929115295
discriminator_expert_accuracy: 0.99921875
discriminator_grad_penalty: 0.00020042093237861988
discriminator_loss: 0.021871121414005754
discriminator_share_entropy: 0.9076546624722446
env: smax-3m
final_eval_episodes: 32
final_mean_team_return: 1.447916745673865
final_metrics:
  ally_units_alive:
    mean: 1.03125
    std: 0.9180269263480239
  battle_won:
    mean: 0.59375
    std: 0.4911323014219285
  enemy_health_left:
    mean: 0.14583333465270698
    std: 0.3255070829509274
  ep_length:
    mean: 49.875
    std: 20.346605982325407
  episode_length:
    mean: 49.875
    std: 20.346605982325407
  win_rate:
    mean: 0.59375
    std: 0.4911323014219285
final_std_team_return: 0.7213480000162943
interrupted: null
model: /work/bench/smax_main/smax-3m-mappo-edrd-s0/mappo/smax-3m_1/smax-3m.zip
n_timesteps: 6000000
num_timesteps: 6000000
reward: edrd
run_folder: /work/bench/smax_main/smax-3m-mappo-edrd-s0/mappo/smax-3m_1
seed: 0
timesteps_per_s: 1754.7
wall_time_s: 3419.3
