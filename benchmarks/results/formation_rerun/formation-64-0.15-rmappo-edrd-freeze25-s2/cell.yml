algo: rmappo
attempts: 2
env: formation-64-0.15
executor: local
final_mean_team_return: 87.77666666666666
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-freeze25-s2/rmappo/formation-64-0.15_2
seed: 2
status: done
updated: '2026-12-22T00:54:50Z'
variant: freeze25
variant_args:
- -params
- edrd.train_until:2500000
wall_time_s: 2406.6
