algo: rmappo
attempts: 2
env: formation-64-0.15
executor: local
final_mean_team_return: 83.39333333333332
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-dlin-s0/rmappo/formation-64-0.15_2
seed: 0
status: done
updated: '2026-12-22T00:17:15Z'
variant: dlin
variant_args:
- -params
- edrd.learning_rate:lin_3e-4
wall_time_s: 2433.0
