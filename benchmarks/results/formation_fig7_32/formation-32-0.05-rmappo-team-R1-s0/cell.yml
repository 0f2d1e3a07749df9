algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 11.23884502540068
n_demos: null
reward: team
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-team-R1-s0/rmappo/formation-32-0.05_1
seed: 0
status: done
updated: '2026-12-20T04:17:51Z'
variant: R1
variant_args:
- --env-kwargs
- reward_preset:R1
wall_time_s: 3045.9
