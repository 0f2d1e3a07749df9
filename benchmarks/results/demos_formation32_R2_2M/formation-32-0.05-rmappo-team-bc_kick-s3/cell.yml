algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: -1.1
n_demos: null
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc_kick-s3/rmappo/formation-32-0.05_1
seed: 3
status: done
updated: '2026-12-25T13:56:42Z'
variant: bc_kick
variant_args:
- --bc-epochs
- '100'
- -params
- demo_loss.coef:1.0
wall_time_s: 509.2
