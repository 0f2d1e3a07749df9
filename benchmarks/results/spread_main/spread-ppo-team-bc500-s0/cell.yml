algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -25.629505785680248
n_demos: null
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s0/ppo/spread_1
seed: 0
status: done
updated: '2026-12-17T06:04:49Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 1628.8
