algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: -0.3
n_demos: null
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-rollin_kick-s4/rmappo/formation-32-0.05_1
seed: 4
status: done
updated: '2026-12-25T15:01:05Z'
variant: rollin_kick
variant_args:
- -params
- roll_in.enabled:True
- demo_loss.coef:1.0
wall_time_s: 510.3
