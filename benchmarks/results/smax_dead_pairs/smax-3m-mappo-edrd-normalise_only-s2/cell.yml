algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 0.7416667088400573
n_demos: null
reward: edrd
run_folder: /work/bench/smax_dead_pairs/smax-3m-mappo-edrd-normalise_only-s2/mappo/smax-3m_1
seed: 2
status: done
updated: '2026-12-18T20:20:33Z'
variant: normalise_only
variant_args:
- -params
- edrd.dead_expert_pairs:normalise_only
wall_time_s: 2664.6
