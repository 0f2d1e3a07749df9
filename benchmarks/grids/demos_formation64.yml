# Issue 47 ladder, the expensive rung: formation-64x64-0.15, rmappo at the zoo entry (5M steps, 128 demonstration
# pairs). MAPPO + team reaches 0.39 and IPPO + team 0.50 here (3 seeds each, formation_table3_park); the
# demonstration loss (kick) goes up the ladder for clearing 32x32-0.05 R2 at 2M (demos_formation32_R2_2M).
#   python -m edrd_sb3.benchmark run benchmarks/grids/demos_formation64.yml -o bench/demos_formation64 --jobs 2 --seeds 0
#   python -m edrd_sb3.benchmark report bench/demos_formation64 --score success --curve-metric success
envs: [formation-64-0.15]
algos: [rmappo]
rewards: [team]
seeds: [0]
train_args: [--verbose, "0", --save-freq, "1000000"]
variants:
  # the baseline at the same budget: MAPPO + team, no demonstrations
  - {name: team, rewards: [team], args: []}
  - {name: bc, rewards: [team], args: [--bc-epochs, "100"]}
  # demonstration loss: coef 1 decaying linearly to 0 at half the run
  - {name: kick, rewards: [team], args: [-params, "demo_loss.coef:1.0"]}
