algo: rmappo
best_mean_team_return: 50.3
commit: 254baa6
discriminator_agent_accuracy: 0.8562500000000001
discriminator_d_agent: 0.17044545412063597
discriminator_d_expert: 0.8255531907081605
discriminator_expert_accuracy: 1.0
discriminator_grad_penalty: 0.001884370343759656
discriminator_loss: 0.13817588090896604
discriminator_share_entropy: 0.9462692593717509
env: formation-32-0.15
final_eval_env_kwargs:
  map_pool: eval
final_eval_episodes: 100
final_mean_team_return: 24.273333333333333
final_metrics:
  agents_on_goal:
    mean: 0.24
    std: 0.6019966777316964
  collision:
    mean: 0.82
    std: 0.38418745424597095
  collisions:
    mean: 0.82
    std: 0.38418745424597095
  ep_length:
    mean: 52.04
    std: 42.36600524005066
  formation_loss:
    mean: 2.4634478372979474
    std: 3.283837053862721
  makespan:
    mean: 52.04
    std: 42.36600524005066
  mean_goal_distance:
    mean: 27.726666666666667
    std: 22.132398574638643
  mean_step_reward:
    mean: -0.09569136597045005
    std: 1.2526846999030703
  success:
    mean: 0.02
    std: 0.13999999999999999
final_std_team_return: 23.75183642022935
interrupted: null
model: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s2/rmappo/formation-32-0.15_1/formation-32-0.15.zip
n_timesteps: 2000000
num_timesteps: 2004480
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s2/rmappo/formation-32-0.15_1
seed: 2
timesteps_per_s: 1122.6
wall_time_s: 1785.6
