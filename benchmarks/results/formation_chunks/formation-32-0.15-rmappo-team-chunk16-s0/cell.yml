algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: 48.02333333333333
n_demos: null
reward: team
run_folder: /work/bench/formation_chunks/formation-32-0.15-rmappo-team-chunk16-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-16T20:32:12Z'
variant: chunk16
variant_args:
- -params
- chunk_length:16
wall_time_s: 1202.7
