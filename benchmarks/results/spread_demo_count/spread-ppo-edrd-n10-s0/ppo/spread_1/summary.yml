algo: ppo
best_mean_team_return: -51.274751816544764
commit: b8da552
discriminator_agent_accuracy: 0.99296875
discriminator_d_agent: 0.017152858525514604
discriminator_d_expert: 0.9561276435852051
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.0001118161206250079
discriminator_loss: 0.008841500710695982
discriminator_share_entropy: 1.0892058911978961
env: spread
final_eval_episodes: 100
final_mean_team_return: -47.141115749641514
final_metrics:
  collisions:
    mean: 0.07
    std: 0.25514701644346144
  ep_length:
    mean: 25.0
    std: 0.0
  landmarks_covered:
    mean: 0.1
    std: 0.33166247903553997
final_std_team_return: 10.685085656775426
interrupted: null
model: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s0/ppo/spread_1/spread.zip
n_timesteps: 2000000
num_timesteps: 2002944
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s0/ppo/spread_1
seed: 0
timesteps_per_s: 2716.2
wall_time_s: 737.4
