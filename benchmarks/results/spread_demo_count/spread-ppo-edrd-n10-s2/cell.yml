algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -86.32798922211349
n_demos: 10
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n10-s2/ppo/spread_1
seed: 2
status: done
updated: '2026-12-17T09:11:30Z'
variant: n10
variant_args:
- -params
- n_demos:10
wall_time_s: 600.0
