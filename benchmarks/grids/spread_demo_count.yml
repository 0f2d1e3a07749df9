# Paper Fig. 9: final return vs number of demonstrations on spread, 2M steps, 3 seeds per point.
# `n_demos` declares each variant's count, so `report` plots demo_count_spread_ppo.png.
# Run with the spread entry of zoo_configs/ppo.yml as it was until 2026-12-17 (before Optuna's entry became the
# default); the -params below pin those values, so the grid reproduces its archived runs.
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_demo_count.yml -o bench/spread_demo_count --jobs 2
envs: [spread]
algos: [ppo]
rewards: [edrd]
seeds: [0, 1, 2]
train_args: [-n, "2000000", --verbose, "0", --save-freq, "500000", "-params", "n_steps:128", "batch_size:1536", "n_epochs:10", "learning_rate:3.0e-4",
             "gamma:0.99", "gae_lambda:0.95", "clip_range:0.2", "ent_coef:0.01", "vf_coef:0.5", "edrd.label_smoothing:0.0",
             "edrd.learning_rate:3.0e-4", "edrd.n_updates:5"]
variants:
  - {name: n10, args: [-params, "n_demos:10"], n_demos: 10}
  - {name: n100, args: [-params, "n_demos:100"], n_demos: 100}
  - {name: n1000, args: [-params, "n_demos:1000"], n_demos: 1000}
  - {name: n10000, args: [-params, "n_demos:10000"], n_demos: 10000}
