algo: rmappo
attempts: 2
env: formation-32-0.15
error: train of formation-32-0.15-rmappo-edrd-gp100_smooth25-s1 stopped on a signal
  (exit -15) after saving a snapshot
executor: local
final_mean_team_return: 46.99333333333333
n_demos: null
reward: edrd
run_folder: /work/bench/formation_uncertain_d/formation-32-0.15-rmappo-edrd-gp100_smooth25-s1/rmappo/formation-32-0.15_2
seed: 1
status: done
updated: '2026-12-18T04:32:23Z'
variant: gp100_smooth25
variant_args:
- -params
- edrd.grad_penalty:100.0
- edrd.label_smoothing:0.25
wall_time_s: 0.0
