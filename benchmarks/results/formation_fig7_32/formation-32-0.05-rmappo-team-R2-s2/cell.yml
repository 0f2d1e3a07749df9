algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: -0.2
n_demos: null
reward: team
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-team-R2-s2/rmappo/formation-32-0.05_1
seed: 2
status: done
updated: '2026-12-24T22:57:12Z'
variant: R2
variant_args:
- --env-kwargs
- reward_preset:R2
wall_time_s: 478.0
