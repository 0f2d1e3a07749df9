algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -25.372530409933926
n_demos: null
reward: team
run_folder: /work/bench/spread_main/spread-ppo-team-bc500-s3/ppo/spread_1
seed: 3
status: done
updated: '2026-12-15T20:27:15Z'
variant: bc500
variant_args:
- --bc-epochs
- '500'
wall_time_s: 2260.2
