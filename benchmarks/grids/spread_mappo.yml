# Issue MAPPO's table on spread: IPPO and MAPPO, each with the team reward and with EDRD, at the zoo
# budget, 5 seeds (IPPO + team + BC 500 is in spread_main.yml). Results: docs/results.md#spread
# The -params pin the PPO settings MAPPO was measured with (ppo.yml's and mappo.yml's spread entry until 2026-12-17), so the ppo cells differ from the mappo cells only in the critic.
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_mappo.yml -o bench/spread_mappo --jobs 2
#   python -m edrd_sb3.benchmark report bench/spread_mappo
envs: [spread]
algos: [ppo, mappo]
rewards: [edrd, team]
seeds: [0, 1, 2, 3, 4]
train_args: [--verbose, "0", --save-freq, "500000", "-params", "n_steps:128", "batch_size:1536", "n_epochs:10", "learning_rate:3.0e-4",
             "gamma:0.99", "gae_lambda:0.95", "clip_range:0.2", "ent_coef:0.01", "vf_coef:0.5", "edrd.label_smoothing:0.0",
             "edrd.learning_rate:3.0e-4", "edrd.n_updates:5"]
