algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 37.49
n_demos: null
reward: edrd
run_folder: /work/bench/formation_fresh_maps/formation-32-0.15-rmappo-edrd-fresh_gp100_smooth25-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-18T06:15:57Z'
variant: fresh_gp100_smooth25
variant_args:
- -params
- edrd.grad_penalty:100.0
- edrd.label_smoothing:0.25
wall_time_s: 1704.8
