algo: rmappo
attempts: 1
env: formation-32-0.15
executor: local
final_mean_team_return: -6.33
n_demos: null
reward: edrd
run_folder: /work/bench/formation_collisions/formation-32-0.15-rmappo-edrd-eq20-s0/rmappo/formation-32-0.15_1
seed: 0
status: done
updated: '2026-12-15T20:59:41Z'
variant: eq20
variant_args:
- -params
- edrd.sign_aware:false
wall_time_s: 3288.5
