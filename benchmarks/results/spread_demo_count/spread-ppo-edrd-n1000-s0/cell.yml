algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -32.83761375335094
n_demos: 1000
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s0/ppo/spread_1
seed: 0
status: done
updated: '2026-12-17T07:56:18Z'
variant: n1000
variant_args:
- -params
- n_demos:1000
wall_time_s: 672.2
