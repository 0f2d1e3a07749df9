# The first honest table on spread (issue 11): the zoo budget (5M steps), 5 seeds each for EDRD, the
# uniform-shares control, the plain team reward and the team reward after a 500-epoch BC warm start.
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_main.yml -o bench/spread_main --jobs 2
#   python -m edrd_sb3.benchmark report bench/spread_main
envs: [spread]
algos: [ppo]
rewards: [edrd, uniform, team]
seeds: [0, 1, 2, 3, 4]
train_args: [--verbose, "0", --save-freq, "500000"]   # checkpoints, so an interrupted cell continues from one
variants:
  - name: default
  - name: bc500
    args: [--bc-epochs, "500"]
    rewards: [team]
