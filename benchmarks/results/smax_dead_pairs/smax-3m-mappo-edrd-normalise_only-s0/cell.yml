algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 1.4458334078080952
n_demos: null
reward: edrd
run_folder: /work/bench/smax_dead_pairs/smax-3m-mappo-edrd-normalise_only-s0/mappo/smax-3m_1
seed: 0
status: done
updated: '2026-12-18T19:32:06Z'
variant: normalise_only
variant_args:
- -params
- edrd.dead_expert_pairs:normalise_only
wall_time_s: 3316.9
