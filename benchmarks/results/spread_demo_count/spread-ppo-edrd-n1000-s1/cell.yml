algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -31.925183813137902
n_demos: 1000
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n1000-s1/ppo/spread_1
seed: 1
status: done
updated: '2026-12-17T09:39:38Z'
variant: n1000
variant_args:
- -params
- n_demos:1000
wall_time_s: 818.1
