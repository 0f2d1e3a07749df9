algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 12.31897624517321
n_demos: null
reward: team
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-team-R1-s2/rmappo/formation-32-0.05_1
seed: 2
status: done
updated: '2026-12-24T22:28:51Z'
variant: R1
variant_args:
- --env-kwargs
- reward_preset:R1
wall_time_s: 808.0
