algo: rmappo
attempts: 2
env: formation-64-0.15
executor: local
final_mean_team_return: 65.10333333333334
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-gate90-s1/rmappo/formation-64-0.15_2
seed: 1
status: done
updated: '2026-12-21T23:47:57Z'
variant: gate90
variant_args:
- -params
- edrd.max_accuracy:0.9
wall_time_s: 2193.5
