algo: mappo
best_mean_team_return: 2.0000001162290575
commit: e744290
env: smax-3m
final_eval_episodes: 96
final_mean_team_return: 1.8750000927442063
final_metrics:
  ally_units_alive:
    mean: 1.6979166666666667
    std: 0.9142368364136043
  battle_won:
    mean: 0.8958333333333334
    std: 0.30547663122114954
  enemy_health_left:
    mean: 0.020833334342266124
    std: 0.07534642549982573
  ep_length:
    mean: 13.40625
    std: 1.5177980555726114
  episode_length:
    mean: 13.40625
    std: 1.5177980555726114
  win_rate:
    mean: 0.8958333333333334
    std: 0.30547663122114954
final_std_team_return: 0.3692146476462789
interrupted: null
model: expert/mappo/smax-3m_1/smax-3m.zip
n_timesteps: 6000000
num_timesteps: 6000000
reward: team
run_folder: expert/mappo/smax-3m_1
seed: 0
timesteps_per_s: 1759.1
wall_time_s: 3410.9
