algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: -2.6
n_demos: null
reward: edrd
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-edrd-R2-s0/rmappo/formation-32-0.05_1
seed: 0
status: done
updated: '2026-12-24T17:23:16Z'
variant: R2
variant_args:
- --env-kwargs
- reward_preset:R2
wall_time_s: 544.0
