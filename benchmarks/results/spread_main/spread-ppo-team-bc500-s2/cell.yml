algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -25.134447999459443
n_demos: null
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s2/ppo/spread_1
seed: 2
status: done
updated: '2026-12-16T21:02:33Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 2034.5
