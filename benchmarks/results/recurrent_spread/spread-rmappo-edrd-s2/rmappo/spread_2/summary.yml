algo: rmappo
best_mean_team_return: -32.444342775561225
commit: '9862066'
discriminator_agent_accuracy: 0.64140625
discriminator_d_agent: 0.49819731712341303
discriminator_d_expert: 0.502436888217926
discriminator_expert_accuracy: 0.78515625
discriminator_grad_penalty: 0.00020362366340123114
discriminator_loss: 0.4978346705436707
discriminator_share_entropy: 1.0985871936612788
env: spread
final_eval_episodes: 100
final_mean_team_return: -33.5672671706849
final_metrics:
  collisions:
    mean: 0.13
    std: 0.33630343441600474
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.1
    std: 0.30000000000000004
final_std_team_return: 9.769025557703191
interrupted: null
model: /work/bench/recurrent_spread/spread-rmappo-edrd-s2/rmappo/spread_2/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-rmappo-edrd-s2/rmappo/spread_2
seed: 2
timesteps_per_s: 824.5
wall_time_s: 834.6
