# Paper Fig. 9: final return vs number of demonstrations on spread, 2M steps, 3 seeds per point.
# `n_demos` declares each variant's count, so `report` plots demo_count_spread_ppo.png.
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_demo_count.yml -o bench/spread_demo_count --jobs 2
envs: [spread]
algos: [ppo]
rewards: [edrd]
seeds: [0, 1, 2]
train_args: [-n, "2000000", --verbose, "0", --save-freq, "500000"]
variants:
  - {name: n10, args: [-params, "n_demos:10"], n_demos: 10}
  - {name: n100, args: [-params, "n_demos:100"], n_demos: 100}
  - {name: n1000, args: [-params, "n_demos:1000"], n_demos: 1000}
  - {name: n10000, args: [-params, "n_demos:10000"], n_demos: 10000}
