algo: ppo
attempts: 1
env: communication
executor: local
final_mean_team_return: -8.976188035864086
n_demos: null
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-bc500-s2/ppo/communication_1
seed: 2
status: done
updated: '2026-12-17T23:35:05Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 1264.5
