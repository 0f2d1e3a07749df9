algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 34.046666666666674
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-freeze25-s1/rmappo/formation-64-0.15_1
seed: 1
status: done
updated: '2026-12-21T21:22:45Z'
variant: freeze25
variant_args:
- -params
- edrd.train_until:2500000
wall_time_s: 2403.7
