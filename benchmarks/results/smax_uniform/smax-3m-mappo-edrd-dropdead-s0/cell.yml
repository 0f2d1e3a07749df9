algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 1.627083427971229
n_demos: null
reward: edrd
run_folder: /work/bench/smax_uniform/smax-3m-mappo-edrd-dropdead-s0/mappo/smax-3m_1
seed: 0
status: done
updated: '2026-12-21T14:19:58Z'
variant: dropdead
variant_args:
- -params
- edrd.dead_shares:drop
- -n
- '3000000'
wall_time_s: 2220.3
