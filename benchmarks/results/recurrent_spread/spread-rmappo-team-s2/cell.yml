algo: rmappo
attempts: 2
env: spread
error: train of spread-rmappo-team-s2 stopped on a signal (exit 143) after saving
  a snapshot
executor: local
final_mean_team_return: -34.96808821277839
n_demos: null
reward: team
run_folder: /work/bench/recurrent_spread/spread-rmappo-team-s2/rmappo/spread_2
seed: 2
status: done
updated: '2026-12-17T20:19:29Z'
variant: default
variant_args: []
wall_time_s: 1245.7
