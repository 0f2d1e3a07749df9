algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 1.7233333333333332
n_demos: null
reward: edrd
run_folder: /work/bench/formation_fig7_32/formation-32-0.05-rmappo-edrd-R1-s1/rmappo/formation-32-0.05_1
seed: 1
status: done
updated: '2026-12-24T17:43:09Z'
variant: R1
variant_args:
- --env-kwargs
- reward_preset:R1
wall_time_s: 659.8
