# Paper Fig. 7: robustness to the reward design on 64x64, density 0.15. R0 dense progress, R1 dense +
# formation penalty, R2 sparse, R3 sparse + formation penalty (the env's reward_preset), EDRD vs MAPPO
# (both with the centralised critic), 3 seeds; `report` tabulates success and formation loss per preset (one variant each).
#   python -m edrd_sb3.benchmark run benchmarks/grids/formation_fig7.yml -o bench/formation_fig7 --jobs 2
#   python -m edrd_sb3.benchmark report bench/formation_fig7 --score success --bar-metric success formation_loss
envs: [formation-64-0.15]
algos: [rmappo]   # the paper's MAPPO-GRU (feed-forward learners never reach the goal: docs/results.md#formation)
rewards: [edrd, team]
seeds: [0, 1, 2]
# follows FormationEnv's default park_on_goal:True (since 2026-12-20); cells archived before that ran park off
train_args: [--verbose, "0", --save-freq, "500000"]
variants:
  - {name: R0, args: [--env-kwargs, "reward_preset:R0"]}
  - {name: R1, args: [--env-kwargs, "reward_preset:R1"]}
  - {name: R2, args: [--env-kwargs, "reward_preset:R2"]}
  - {name: R3, args: [--env-kwargs, "reward_preset:R3"]}
