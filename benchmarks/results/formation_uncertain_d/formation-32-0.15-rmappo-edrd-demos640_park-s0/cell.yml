algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 43.82666666666667
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640_park-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-18T07:03:43Z'
variant: demos640_park
variant_args:
- -params
- n_demos:640
- --env-kwargs
- park_on_goal:True
wall_time_s: 1449.2
