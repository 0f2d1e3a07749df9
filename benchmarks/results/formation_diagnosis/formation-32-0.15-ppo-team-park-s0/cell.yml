algo: ppo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 36.27333333333333
n_demos: null
reward: team
run_folder: /work/bench/formation_park/formation-32-0.15-ppo-team-park-s0/ppo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-15T16:04:22Z'
variant: park
variant_args:
- --env-kwargs
- park_on_goal:True
wall_time_s: 547.4
