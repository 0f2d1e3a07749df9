algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 38.460000000000015
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-smooth25-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-16T21:31:49Z'
variant: smooth25
variant_args:
- -params
- edrd.label_smoothing:0.25
wall_time_s: 1285.6
