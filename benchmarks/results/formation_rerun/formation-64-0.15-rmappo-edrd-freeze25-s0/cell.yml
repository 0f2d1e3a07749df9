algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 76.03666666666668
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collapse/formation-64-0.15-rmappo-edrd-freeze25-s0/rmappo/formation-64-0.15_1
seed: 0
status: done
updated: '2026-12-21T20:12:36Z'
variant: freeze25
variant_args:
- -params
- edrd.train_until:2500000
wall_time_s: 3175.5
