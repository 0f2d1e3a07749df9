algo: mappo
best_mean_team_return: -7.927387425045202
commit: 117cd4f
discriminator_agent_accuracy: 0.5859375
discriminator_agent_accuracy/listener: 0.5609375
discriminator_agent_accuracy/speaker: 0.6109375
discriminator_d_agent: 0.4912909507751465
discriminator_d_agent/listener: 0.4862262547016144
discriminator_d_agent/speaker: 0.49635564684867867
discriminator_d_expert: 0.5211450099945069
discriminator_d_expert/listener: 0.5302667617797852
discriminator_d_expert/speaker: 0.5120232582092286
discriminator_expert_accuracy: 0.590625
discriminator_expert_accuracy/listener: 0.6906249999999999
discriminator_expert_accuracy/speaker: 0.49062500000000003
discriminator_grad_penalty: 0.0003042146017833147
discriminator_grad_penalty/listener: 0.0005660554859787225
discriminator_grad_penalty/speaker: 4.237371758790687e-05
discriminator_loss: 0.48699885308742524
discriminator_loss/listener: 0.477273166179657
discriminator_loss/speaker: 0.4967245399951935
discriminator_share_entropy: 0.6900809495543013
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.52775869096228
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.03960744093668322
    std: 0.019350272598856414
  reached:
    mean: 1.0
    std: 0.0
final_std_team_return: 8.618210039205279
interrupted: null
model: /work/bench/communication_mappo/communication-mappo-edrd-s0/mappo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/communication_mappo/communication-mappo-edrd-s0/mappo/communication_1
seed: 0
timesteps_per_s: 2239.6
wall_time_s: 2233.1
