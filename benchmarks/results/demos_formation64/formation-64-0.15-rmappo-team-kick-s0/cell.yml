algo: rmappo
attempts: 1
env: formation-64-0.15
executor: local
final_mean_team_return: 98.51333333333336
n_demos: null
reward: team
run_folder: /work/bench/demos_formation64/formation-64-0.15-rmappo-team-kick-s0/rmappo/formation-64-0.15_1
seed: 0
status: done
updated: '2026-12-25T13:58:47Z'
variant: kick
variant_args:
- -params
- demo_loss.coef:1.0
wall_time_s: 1367.3
