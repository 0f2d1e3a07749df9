# Issue 13: on smax-3m MAPPO + EDRD won 59 % against the team reward's 90 % (seed 0, docs/results.md#smax-experts),
# with a discriminator that separates expert and agent pairs almost perfectly (D 0.96 / 0.03). The two ways of
# keeping D uncertain that helped on formation (benchmarks/grids/formation_uncertain_d.yml): a 10x R1 penalty
# stacked with label smoothing (gp100_smooth25: 29 % / 51 % success on formation seeds 0 / 1, where the default
# failed), and half uniform shares (mix50, edrd.uniform_mix, not in the paper). fstd1: the std floor of D's input
# normalisation at 1 instead of 0.01 (edrd.min_feature_std): without the dead units' zero rows the expert's own
# position_y has std 0.035, so a marine off its band is ~30 std out. Run it in the SMAX venv (docs/smax.md).
#   XLA_FLAGS="--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1" \
#     .venv-smax/bin/python -m edrd_sb3.benchmark run benchmarks/grids/smax_uncertain_d.yml --seeds 0 -o bench/smax_uncertain_d --jobs 1
#   python -m edrd_sb3.benchmark report bench/smax_uncertain_d benchmarks/results/smax_main benchmarks/results/smax_expert --curve-metric win_rate
envs: [smax-3m]
algos: [mappo]
rewards: [edrd]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000", --final-eval-episodes, "32"]
variants:
  - name: gp100_smooth25
    args: [-params, "edrd.grad_penalty:100.0", "edrd.label_smoothing:0.25"]
  - name: mix50
    args: [-params, "edrd.uniform_mix:0.5"]
  - name: fstd1
    args: [-params, "edrd.min_feature_std:1.0"]
