algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 40.50000000000001
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-demos640-s1/rmappo/formation-32-0.15_1
seed: 1
status: done
updated: '2026-12-18T03:13:54Z'
variant: demos640
variant_args:
- -params
- n_demos:640
wall_time_s: 1493.2
