algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 35.01666666666667
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s2/rmappo/formation-32-0.15_1
seed: 2
status: done
updated: '2026-12-18T05:05:36Z'
variant: gp100_smooth25
variant_args:
- -params
- edrd.grad_penalty:100.0
- edrd.label_smoothing:0.25
wall_time_s: 1851.4
