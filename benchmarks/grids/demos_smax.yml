# Issue 47's ladder, SMAX rung: do demonstrations help MAPPO on SMAX 3m (then 8m)? The mechanisms that left 0 on
# formation's sparse preset R2 (docs/demonstrations.md#screening-results), against MAPPO + team and + BC warm start,
# at the zoo budget, 32 held-out battles per final evaluation, one seed per mechanism first. Demonstrations
# come from the map's shipped expert (edrd_sb3/experts/trained/); run it in the SMAX venv:
#   XLA_FLAGS="--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1" \
#     .venv-smax/bin/python -m edrd_sb3.benchmark run benchmarks/grids/demos_smax.yml -o bench/demos_smax --jobs 2
#   python -m edrd_sb3.benchmark report bench/demos_smax --score win_rate --curve-metric win_rate
envs: [smax-3m]
algos: [mappo]
rewards: [team, uniform]
seeds: [0]
train_args: [--verbose, "0", --save-freq, "500000", --final-eval-episodes, "32"]
variants:
  - {name: team, rewards: [team], args: []}
  - {name: bc, rewards: [team], args: [--bc-epochs, "100"]}
  # demonstration loss: coef 1 decaying linearly to 0 at half the run (action masks respected)
  - {name: kick, rewards: [team], args: [-params, "demo_loss.coef:1.0"]}
  # the additive form of the paper's D: R / n + eta_t zeta_i, eta fading linearly from 0.1 to 0 at half the run
  - {name: additive, rewards: [uniform], args: [-params, "edrd.bonus_coef:0.1", "edrd.bonus_decay:linear", "edrd.bonus_until:0.5"]}
