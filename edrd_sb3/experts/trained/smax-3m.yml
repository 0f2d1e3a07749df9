env: smax-3m
algo: mappo
reward: team
seed: 0
command: python -m edrd_sb3.train --algo mappo --env smax-3m --reward team --seed
  0 -f expert --save-freq 500000 --verbose 0 --final-eval-episodes 96
commit: e744290
n_timesteps: 6000000
wall_time_s: 3410.9
evaluation:
  episodes: 96
  mean_team_return: 1.8750000927442063
  ally_units_alive: 1.6979166666666667
  battle_won: 0.8958333333333334
  enemy_health_left: 0.020833334342266124
  ep_length: 13.40625
  episode_length: 13.40625
  win_rate: 0.8958333333333334
shipped: '2026-12-15'
