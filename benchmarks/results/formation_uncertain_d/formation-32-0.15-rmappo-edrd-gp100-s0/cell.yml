algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 38.29333333333334
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-18T01:32:13Z'
variant: gp100
variant_args:
- -params
- edrd.grad_penalty:100.0
wall_time_s: 1710.3
