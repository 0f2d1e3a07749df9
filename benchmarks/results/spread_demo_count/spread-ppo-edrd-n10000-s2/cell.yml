algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -33.51090489615407
n_demos: 10000
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10000-s2/ppo/spread_1
seed: 2
status: done
updated: '2026-12-17T09:50:28Z'
variant: n10000
variant_args:
- -params
- n_demos:10000
wall_time_s: 706.7
