algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 50.156666666666666
n_demos: null
reward: team
run_folder: /work/bench/demos_formation32_2M/formation-32-0.15-rmappo-team-kick-s1/rmappo/formation-32-0.15_1
seed: 1
status: done
updated: '2026-12-25T14:34:45Z'
variant: kick
variant_args:
- -params
- demo_loss.coef:1.0
wall_time_s: 674.1
