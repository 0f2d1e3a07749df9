algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 95.73333333333333
n_demos: null
reward: team
run_folder: /work/bench/formation_table3/formation-64-0.15-rmappo-team-n10m-s1/rmappo/formation-64-0.15_1
seed: 1
status: done
updated: '2026-12-18T17:52:44Z'
variant: n10m
variant_args:
- -n
- '10000000'
wall_time_s: 7341.5
