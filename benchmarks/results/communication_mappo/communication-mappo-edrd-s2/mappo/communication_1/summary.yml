algo: mappo
best_mean_team_return: -7.923573003072329
commit: b32e07a
discriminator_agent_accuracy: 0.554296875
discriminator_agent_accuracy/listener: 0.51953125
discriminator_agent_accuracy/speaker: 0.5890625
discriminator_d_agent: 0.49533188343048096
discriminator_d_agent/listener: 0.489245057106018
discriminator_d_agent/speaker: 0.5014187097549438
discriminator_d_expert: 0.5144508600234985
discriminator_d_expert/listener: 0.5204983115196229
discriminator_d_expert/speaker: 0.5084034085273742
discriminator_expert_accuracy: 0.5542968749999999
discriminator_expert_accuracy/listener: 0.65078125
discriminator_expert_accuracy/speaker: 0.45781249999999996
discriminator_grad_penalty: 0.00027258515838184393
discriminator_grad_penalty/listener: 0.0004206789599265903
discriminator_grad_penalty/speaker: 0.00012449135683709756
discriminator_loss: 0.4939098119735718
discriminator_loss/listener: 0.4857172250747681
discriminator_loss/speaker: 0.5021023988723755
discriminator_share_entropy: 0.6903186881327344
env: communication
final_eval_episodes: 100
final_mean_team_return: -8.526645841008504
final_metrics:
  ep_length:
    mean: 25.0
    std: 0.0
  final_distance:
    mean: 0.034885435898559504
    std: 0.018576666224851355
  reached:
    mean: 0.99
    std: 0.09949874371066199
final_std_team_return: 8.742935516771306
interrupted: null
model: /work/bench/communication_mappo/communication-mappo-edrd-s2/mappo/communication_1/communication.zip
n_timesteps: 5000000
num_timesteps: 5001216
reward: edrd
run_folder: /work/bench/communication_mappo/communication-mappo-edrd-s2/mappo/communication_1
seed: 2
timesteps_per_s: 3355.9
wall_time_s: 1490.3
