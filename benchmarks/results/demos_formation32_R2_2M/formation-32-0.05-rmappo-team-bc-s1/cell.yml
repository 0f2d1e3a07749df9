algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 4.9
n_demos: null
reward: team
run_folder: /work/bench/demos_formation32_R2_2M/formation-32-0.05-rmappo-team-bc-s1/rmappo/formation-32-0.05_1
seed: 1
status: done
updated: '2026-12-25T13:32:44Z'
variant: bc
variant_args:
- --bc-epochs
- '100'
wall_time_s: 530.5
