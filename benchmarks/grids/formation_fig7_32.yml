# Paper Fig. 7 on the smallest setting where the team reward finishes: 32x32, density 0.05, with park_on_goal
# (team reward 0.96 [0.94, 0.98] held-out over 3 seeds there, docs/results.md). formation_fig7.yml is the paper's
# 64x64-0.15 version; at 64 one 10M cell costs ~1.7 CPU-hours, so the 24 cells of that grid need a cluster.
# R0 dense progress, R1 dense + formation penalty, R2 sparse, R3 sparse + formation penalty (reward_preset,
# formation_coef 0.5), EDRD vs MAPPO (both rmappo), 3 seeds. R0 with the team reward is formation_park.yml's team_park.
#   python -m edrd_sb3.benchmark run benchmarks/grids/formation_fig7_32.yml -o bench/formation_fig7_32 --jobs 2
#   python -m edrd_sb3.benchmark report bench/formation_fig7_32 --score success --curve-metric success --bar-metric success formation_loss
envs: [formation-32-0.05]
algos: [rmappo]
rewards: [team, edrd]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000", --env-kwargs, "park_on_goal:True"]
variants:
  - {name: R0, args: [--env-kwargs, "reward_preset:R0"]}
  - {name: R1, args: [--env-kwargs, "reward_preset:R1"]}
  - {name: R2, args: [--env-kwargs, "reward_preset:R2"]}
  - {name: R3, args: [--env-kwargs, "reward_preset:R3"]}
