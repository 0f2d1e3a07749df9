algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 36.596666666666664
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-upd1-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-18T01:32:37Z'
variant: upd1
variant_args:
- -params
- edrd.n_updates:1
wall_time_s: 1734.7
