algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: -10.0
n_demos: null
reward: team
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-team-R3-s1/rmappo/formation-32-0.05_1
seed: 1
status: done
updated: '2026-12-24T22:48:47Z'
variant: R3
variant_args:
- --env-kwargs
- reward_preset:R3
wall_time_s: 549.1
