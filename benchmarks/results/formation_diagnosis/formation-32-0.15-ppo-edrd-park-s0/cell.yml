algo: ppo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 18.21666666666666
n_demos: null
reward: edrd
run_folder: /work/bench/formation_park/formation-32-0.15-ppo-edrd-park-s0/ppo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-15T15:55:08Z'
variant: park
variant_args:
- --env-kwargs
- park_on_goal:True
wall_time_s: 378.2
