algo: ppo
attempts: 1
env: spread
executor: local
final_mean_team_return: -32.46295581132906
n_demos: 100
reward: edrd
run_folder: /work/bench/spread_demo_count/spread-ppo-edrd-n100-s1/ppo/spread_1
seed: 1
status: done
updated: '2026-12-17T08:09:21Z'
variant: n100
variant_args:
- -params
- n_demos:100
wall_time_s: 730.1
