algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 53.01
n_demos: null
reward: team
run_folder: /work/bench/demos_formation32_2M/formation-32-0.15-rmappo-team-kick-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-25T14:43:23Z'
variant: kick
variant_args:
- -params
- demo_loss.coef:1.0
wall_time_s: 494.8
