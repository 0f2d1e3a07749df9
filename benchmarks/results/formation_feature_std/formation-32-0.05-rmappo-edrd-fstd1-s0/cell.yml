algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 42.68333333333332
n_demos: null
reward: edrd
run_folder: /work/bench/formation_feature_std/formation-32-0.05-rmappo-edrd-fstd1-s0/rmappo/formation-32-0.05_1
seed: 0
status: done
updated: '2026-12-18T18:12:52Z'
variant: fstd1
variant_args:
- -params
- edrd.min_feature_std:1.0
wall_time_s: 1436.7
