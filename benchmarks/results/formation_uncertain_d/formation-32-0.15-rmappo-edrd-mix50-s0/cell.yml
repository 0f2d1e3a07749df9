algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 28.763333333333335
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-mix50-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-18T02:47:40Z'
variant: mix50
variant_args:
- -params
- edrd.uniform_mix:0.5
wall_time_s: 1732.2
