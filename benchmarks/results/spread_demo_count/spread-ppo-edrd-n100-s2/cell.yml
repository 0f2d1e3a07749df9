algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -33.51189064364442
n_demos: 100
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s2/ppo/spread_1
seed: 2
status: done
updated: '2026-12-17T09:24:23Z'
variant: n100
variant_args:
- -params
- n_demos:100
wall_time_s: 762.8
