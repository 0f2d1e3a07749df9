# MAPPO (PPO + centralised critic) at the PPO settings Optuna found for IPPO + EDRD on spread (spread_optuna_best.yml,
# ppo.yml's and, since this grid, mappo.yml's spread entry): EDRD vs the team reward, 5 seeds (the MAPPO issue asks 5 on spread), 5M steps.
# The MAPPO issue's goal: MAPPO-EDRD >= 0.9 of the way from random (-53) to the scripted expert (-14.3), ahead of MAPPO-team.
#   python -m edrd_sb3.benchmark run benchmarks/grids/spread_mappo_optuna.yml -o bench/spread_mappo_optuna --jobs 2
#   python -m edrd_sb3.benchmark report bench/spread_mappo_optuna benchmarks/results/spread_optuna_best
envs: [spread]
algos: [mappo]
rewards: [edrd, team]
seeds: [0, 1, 2, 3, 4]
train_args: [--verbose, "0", --save-freq, "500000"]
variants:
  - name: optuna16
    args: [-params, "batch_size:3072", "clip_range:0.1", "ent_coef:6.132914514572491e-08", "gae_lambda:0.98",
           "gamma:0.95", "learning_rate:0.002268520396215285", "max_grad_norm:10.0", "n_epochs:3", "n_steps:256",
           "vf_coef:0.36052356570643107", "edrd.bonus_coef:0.0", "edrd.grad_penalty:10.0", "edrd.label_smoothing:0.25",
           "edrd.learning_rate:0.0005771114485101607", "edrd.loss:'least_squares'", "edrd.n_updates:20",
           "edrd.sign_aware:True"]
