algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 66.40666666666665
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-mix50-s0/rmappo/formation-64-0.15_1
seed: 0
status: done
updated: '2026-12-21T20:12:29Z'
variant: mix50
variant_args:
- -params
- edrd.uniform_mix:0.5
wall_time_s: 3155.3
