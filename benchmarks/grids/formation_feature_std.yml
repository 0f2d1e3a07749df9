# Issue 14: D's inputs are normalised with the demonstrations' statistics, std floored at 0.01. The expert keeps
# formation, so in its 192 (32x32) / 384 (64x64) demonstration pairs 57-65 of the 81 "teammate in this view cell"
# bits never change: an agent that sees a teammate in one of those cells is 100 std out on that input, and D
# separates expert from agent pairs almost perfectly (D 0.94 / 0.04 on 32-0.15 seed 0, 0.87 / 0.12 and 0.84 / 0.15 on
# 32-0.05 seeds 0 / 1).
# fstd1 floors the std at 1 (edrd.min_feature_std:1.0), so no input is more than 1 std from the expert's constant
# value. Compare with formation_table3.yml's rmappo + edrd cells seed by seed (same runs otherwise).
#   python -m edrd_sb3.benchmark run benchmarks/grids/formation_feature_std.yml -o bench/formation_feature_std --jobs 2
#   python -m edrd_sb3.benchmark report bench/formation_feature_std benchmarks/results/formation_table3 --score success --curve-metric success
envs: [formation-32-0.05, formation-32-0.15]
algos: [rmappo]
rewards: [edrd]
variants:
  - {name: fstd1, args: [-params, "edrd.min_feature_std:1.0"]}
seeds: [0, 1, 2]
# park_on_goal:False: measured before park became the default (its archive is park-off)
train_args: [--verbose, "0", --save-freq, "500000", --env-kwargs, "park_on_goal:False"]
