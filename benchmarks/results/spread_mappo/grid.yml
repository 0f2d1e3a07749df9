# Issue MAPPO's table on spread: IPPO and MAPPO, each with the team reward and with EDRD, at the zoo
# budget, 5 seeds (IPPO + team + BC 500 is in spread_main.yml). Results: docs/results.md#spread
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_mappo.yml -o bench/spread_mappo --jobs 2
#   python -m edrd_sb3.benchmark report bench/spread_mappo
envs: [spread]
algos: [ppo, mappo]
rewards: [edrd, team]
seeds: [0, 1, 2, 3, 4]
train_args: [--verbose, "0", --save-freq, "500000"]
