algo: rmappo
attempts: 1
env: formation-32-0.05
executor: local
final_mean_team_return: 55.77000000000001
n_demos: null
reward: team
run_folder: /work/bench/formation_goal_reward/formation-32-0.05-rmappo-team-g50-s1/rmappo/formation-32-0.05_1
seed: 1
status: done
updated: '2026-12-18T16:45:51Z'
variant: g50
variant_args:
- --env-kwargs
- goal_reward:50
wall_time_s: 1108.0
