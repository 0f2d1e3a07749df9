algo: rmappo
best_mean_team_return: -29.47326613429007
commit: fd14a40
discriminator_agent_accuracy: 0.6646484375
discriminator_d_agent: 0.49882032722234726
discriminator_d_expert: 0.5010132968425751
discriminator_expert_accuracy: 0.7326171874999999
discriminator_grad_penalty: 5.423848451755475e-05
discriminator_loss: 0.12445682026445866
discriminator_share_entropy: 1.0986038764840251
env: spread
final_eval_episodes: 100
final_mean_team_return: -27.35588830844337
final_metrics:
  collisions:
    mean: 0.15
    std: 0.3570714214271425
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.53
    std: 0.6849087530467106
final_std_team_return: 7.699809810059886
interrupted: null
model: /work/bench/recurrent_spread_tuned/spread-rmappo-edrd-optuna16-s1/rmappo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/recurrent_spread_tuned/spread-rmappo-edrd-optuna16-s1/rmappo/spread_1
seed: 1
timesteps_per_s: 2106.9
wall_time_s: 950.7
