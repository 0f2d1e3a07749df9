algo: mappo
attempts: 1
env: smax-3m
executor: local
final_mean_team_return: 0.8312500445172191
n_demos: null
reward: edrd
run_folder: /work/bench/smax_uncertain_d/smax-3m-mappo-edrd-gp100_smooth25-s0/mappo/smax-3m_1
seed: 0
status: done
updated: '2026-12-18T05:35:10Z'
variant: gp100_smooth25
variant_args:
- -params
- edrd.grad_penalty:100.0
- edrd.label_smoothing:0.25
wall_time_s: 3602.9
