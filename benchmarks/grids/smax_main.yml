# SMAX win rates (issue 13; SMAX is not SMAC, docs/smax.md): MAPPO-team, MAPPO-EDRD and IPPO-team on 3m,
# 2s3z and 8m at the zoo budgets, 3 seeds, 32 held-out battles per final evaluation. Run it in the SMAX venv.
# EDRD cells collect their demonstrations from the map's shipped expert (edrd_sb3/experts/trained/); a map
# without one fails its EDRD cells with the command that trains one (MAPPO-team seed 0 of this grid is it).
#   XLA_FLAGS="--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1" \
#     .venv-smax/bin/python -m edrd_sb3.benchmark run benchmarks/grids/smax_main.yml -o bench/smax_main --jobs 2
#   python -m edrd_sb3.benchmark report bench/smax_main --curve-metric win_rate
envs: [smax-3m, smax-2s3z, smax-8m]
algos: [mappo, ppo]
rewards: [team, edrd]
seeds: [0, 1, 2]
exclude:
  - {algo: ppo, reward: edrd}
train_args: [--verbose, "0", --save-freq, "500000", --final-eval-episodes, "32"]
