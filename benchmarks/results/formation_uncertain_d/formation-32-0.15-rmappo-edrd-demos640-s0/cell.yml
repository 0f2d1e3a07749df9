algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 37.47
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-18T02:18:59Z'
variant: demos640
variant_args:
- -params
- n_demos:640
wall_time_s: 1840.3
