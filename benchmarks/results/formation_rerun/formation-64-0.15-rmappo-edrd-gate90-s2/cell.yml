algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 89.38
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-gate90-s2/rmappo/formation-64-0.15_1
seed: 2
status: done
updated: '2026-12-22T00:18:01Z'
variant: gate90
variant_args:
- -params
- edrd.max_accuracy:0.9
wall_time_s: 2212.9
