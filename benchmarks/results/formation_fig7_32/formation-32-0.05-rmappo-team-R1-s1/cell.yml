algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 12.034928920543809
n_demos: null
reward: team
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-team-R1-s1/rmappo/formation-32-0.05_1
seed: 1
status: done
updated: '2026-12-20T08:09:20Z'
variant: R1
variant_args:
- --env-kwargs
- reward_preset:R1
wall_time_s: 3639.7
