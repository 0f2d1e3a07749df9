algo: ppo
best_mean_team_return: -8.139259298219725
commit: 06e1a81
discriminator_agent_accuracy: 0.5421875
discriminator_agent_accuracy/listener: 0.47265625
discriminator_agent_accuracy/speaker: 0.6117187500000001
discriminator_d_agent: 0.48193722665309907
discriminator_d_agent/listener: 0.47501128911972046
discriminator_d_agent/speaker: 0.4888631641864777
discriminator_d_expert: 0.5256680011749268
discriminator_d_expert/listener: 0.5344302892684937
discriminator_d_expert/speaker: 0.5169057130813599
discriminator_expert_accuracy: 0.615234375
discriminator_expert_accuracy/listener: 0.7726562499999999
discriminator_expert_accuracy/speaker: 0.45781249999999996
discriminator_grad_penalty: 0.00041048397979466246
discriminator_grad_penalty/listener: 0.0006898806313984096
discriminator_grad_penalty/speaker: 0.00013108732819091528
discriminator_loss: 0.4790937036275864
discriminator_loss/listener: 0.467207932472229
discriminator_loss/speaker: 0.49097947478294374
discriminator_share_entropy: 0.6736186692867425
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.713526482531911
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.08291681861713145
    std: 0.04488423923465858
  reached:
    mean: 0.7
    std: 0.45825756949558394
final_std_team_return: 8.792964175634959
interrupted: null
model: /work/bench/communication_main/communication-ppo-edrd-s2/ppo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/communication_main/communication-ppo-edrd-s2/ppo/communication_1
seed: 2
timesteps_per_s: 2961.9
wall_time_s: 1688.5
