# Issue 13: leaving the dead units' (zero observation, "stop") pairs out of the discriminator's expert side cut
# MAPPO + EDRD on smax-3m from 59 % / 44 % to 9 % / 6 % wins (seeds 0 / 2, docs/results.md). Leaving them out changes
# two things at once: D's input normalisation statistics (the expert's position_y std drops from 0.164 to 0.035) and
# the expert set D is trained on. edrd.dead_expert_pairs takes them apart: normalise_only keeps the dead pairs in the
# statistics only, train_only in the training set only; drop is neither and keep (the default) both.
# Run it in the SMAX venv (docs/smax.md):
#   XLA_FLAGS="--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1" \
#     .venv-smax/bin/python -m edrd_sb3.benchmark run benchmarks/grids/smax_dead_pairs.yml --seeds 0 -o bench/smax_dead_pairs --jobs 1
#   python -m edrd_sb3.benchmark report bench/smax_dead_pairs benchmarks/results/smax_main --score win_rate --curve-metric win_rate
envs: [smax-3m]
algos: [mappo]
rewards: [edrd]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000", --final-eval-episodes, "32"]
variants:
  - name: normalise_only
    args: [-params, "edrd.dead_expert_pairs:normalise_only"]
  - name: train_only
    args: [-params, "edrd.dead_expert_pairs:train_only"]
  - name: drop
    args: [-params, "edrd.dead_expert_pairs:drop"]
