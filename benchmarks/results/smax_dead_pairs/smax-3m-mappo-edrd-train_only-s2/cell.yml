algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 1.250000067288056
n_demos: null
reward: edrd
run_folder: /work/bench/smax_dead_pairs/smax-3m-mappo-edrd-train_only-s2/mappo/smax-3m_1
seed: 2
status: done
updated: '2026-12-18T21:03:10Z'
variant: train_only
variant_args:
- -params
- edrd.dead_expert_pairs:train_only
wall_time_s: 1999.0
