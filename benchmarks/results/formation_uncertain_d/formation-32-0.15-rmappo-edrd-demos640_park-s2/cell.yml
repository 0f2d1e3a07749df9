algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 39.913333333333334
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640_park-s2/rmappo/formation-32-0.15_1
seed: 2
status: done
updated: '2026-12-18T07:03:45Z'
variant: demos640_park
variant_args:
- -params
- n_demos:640
- --env-kwargs
- park_on_goal:True
wall_time_s: 1444.5
