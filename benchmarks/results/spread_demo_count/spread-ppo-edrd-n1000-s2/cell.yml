algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -35.07864432517316
n_demos: 1000
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s2/ppo/spread_1
seed: 2
status: done
updated: '2026-12-17T09:38:12Z'
variant: n1000
variant_args:
- -params
- n_demos:1000
wall_time_s: 813.5
