algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 33.580000000000005
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100-s1/rmappo/formation-32-0.15_1
seed: 1
status: done
updated: '2026-12-18T02:18:25Z'
variant: gp100
variant_args:
- -params
- edrd.grad_penalty:100.0
wall_time_s: 1804.7
