algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -47.141115749641514
n_demos: 10
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s0/ppo/spread_1
seed: 0
status: done
updated: '2026-12-17T07:44:52Z'
variant: n10
variant_args:
- -params
- n_demos:10
wall_time_s: 737.4
