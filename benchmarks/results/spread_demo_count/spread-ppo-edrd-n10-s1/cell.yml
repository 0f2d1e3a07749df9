algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -49.55708783563569
n_demos: 10
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s1/ppo/spread_1
seed: 1
status: done
updated: '2026-12-17T08:08:56Z'
variant: n10
variant_args:
- -params
- n_demos:10
wall_time_s: 746.6
