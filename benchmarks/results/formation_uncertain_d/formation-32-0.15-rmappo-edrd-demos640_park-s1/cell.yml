algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 43.69000000000001
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640_park-s1/rmappo/formation-32-0.15_1
seed: 1
status: done
updated: '2026-12-18T06:31:10Z'
variant: demos640_park
variant_args:
- -params
- n_demos:640
- --env-kwargs
- park_on_goal:True
wall_time_s: 1513.3
