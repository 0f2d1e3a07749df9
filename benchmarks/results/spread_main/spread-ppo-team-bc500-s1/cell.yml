algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -25.58679509490925
n_demos: null
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s1/ppo/spread_1
seed: 1
status: done
updated: '2026-12-16T19:56:21Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 1856.2
