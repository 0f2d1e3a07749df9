# The first honest table on spread (issue 11): the zoo budget (5M steps), 5 seeds each for EDRD, the
# uniform-shares control, the plain team reward and the team reward after a 500-epoch BC warm start.
# Run with the spread entry of zoo_configs/ppo.yml as it was until 2026-12-17 (before Optuna's entry became the
# default); the -params below pin those values, so the grid reproduces its archived runs.
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_main.yml -o bench/spread_main --jobs 2
#   python -m edrd_sb3.benchmark report bench/spread_main
envs: [spread]
algos: [ppo]
rewards: [edrd, uniform, team]
seeds: [0, 1, 2, 3, 4]
# checkpoints, so an interrupted cell continues from one
train_args: [--verbose, "0", --save-freq, "500000", "-params", "n_steps:128", "batch_size:1536", "n_epochs:10", "learning_rate:3.0e-4",
             "gamma:0.99", "gae_lambda:0.95", "clip_range:0.2", "ent_coef:0.01", "vf_coef:0.5", "edrd.label_smoothing:0.0",
             "edrd.learning_rate:3.0e-4", "edrd.n_updates:5"]
variants:
  - name: default
  - name: bc500
    args: [--bc-epochs, "500"]
    rewards: [team]
