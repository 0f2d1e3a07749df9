algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: -10.0
n_demos: null
reward: edrd
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-edrd-R3-s0/rmappo/formation-32-0.05_1
seed: 0
status: done
updated: '2026-12-24T17:31:59Z'
variant: R3
variant_args:
- --env-kwargs
- reward_preset:R3
wall_time_s: 515.0
