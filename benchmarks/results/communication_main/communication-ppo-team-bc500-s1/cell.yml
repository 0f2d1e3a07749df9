algo: ppo
attempts: 1
env: communication
executor: local
final_mean_team_return: -9.222666648210106
n_demos: null
reward: team
run_folder: /work/bench/communication_main/communication-ppo-team-bc500-s1/ppo/communication_1
seed: 1
status: done
updated: '2026-12-17T23:13:18Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 1246.1
