algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 101.64666666666666
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-gate90-s0/rmappo/formation-64-0.15_1
seed: 0
status: done
updated: '2026-12-21T23:03:18Z'
variant: gate90
variant_args:
- -params
- edrd.max_accuracy:0.9
wall_time_s: 2572.3
