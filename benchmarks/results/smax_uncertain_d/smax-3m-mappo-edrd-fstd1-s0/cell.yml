algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 0.34375001792795956
n_demos: null
reward: edrd
run_folder: /work/bench/smax_uncertain_d/smax-3m-mappo-edrd-fstd1-s0/mappo/smax-3m_1
seed: 0
status: done
updated: '2026-12-18T18:03:20Z'
variant: fstd1
variant_args:
- -params
- edrd.min_feature_std:1.0
wall_time_s: 3463.5
