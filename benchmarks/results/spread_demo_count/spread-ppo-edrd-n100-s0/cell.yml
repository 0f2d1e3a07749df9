algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -36.00543412136831
n_demos: 100
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s0/ppo/spread_1
seed: 0
status: done
updated: '2026-12-17T07:44:58Z'
variant: n100
variant_args:
- -params
- n_demos:100
wall_time_s: 743.7
