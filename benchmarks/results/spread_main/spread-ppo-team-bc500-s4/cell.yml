algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -24.513829348309496
n_demos: null
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s4/ppo/spread_1
seed: 4
status: done
updated: '2026-12-17T06:43:37Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 1162.2
