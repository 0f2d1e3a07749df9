algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 6.8
n_demos: null
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s0/rmappo/formation-32-0.05_1
seed: 0
status: done
updated: '2026-12-25T13:04:39Z'
variant: bc
variant_args:
- --bc-epochs
- '100'
wall_time_s: 541.6
