algo: rmappo
attempts: 2
env: spread
error: train of spread-rmappo-edrd-s2 stopped on a signal (exit 143) after saving
  a snapshot
executor: local
final_mean_team_return: -33.5672671706849
n_demos: null
reward: edrd
run_folder: /work/bench/recurrent_spread/spread-rmappo-edrd-s2/rmappo/spread_2
seed: 2
status: done
updated: '2026-12-17T20:12:39Z'
variant: default
variant_args: []
wall_time_s: 834.6
