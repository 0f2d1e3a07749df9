algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 1.58125008828938
n_demos: null
reward: edrd
run_folder: /work/bench/smax_uncertain_d/smax-3m-mappo-edrd-mix50-s0/mappo/smax-3m_1
seed: 0
status: done
updated: '2026-12-18T13:43:40Z'
variant: mix50
variant_args:
- -params
- edrd.uniform_mix:0.5
wall_time_s: 2553.4
