# Communication (speaker-listener) at the zoo budget (5M steps), 3 seeds each for EDRD, uniform shares and team,
# and the team reward after a BC warm start on the same expert demonstrations (bc500: 500 epochs), the stronger
# team baseline that uses the demos too (the MAPPO issue's "IPPO-team + BC 500").
#   python -m edrd_sb3.benchmark run benchmarks/grids/communication_main.yml -o bench/communication_main --jobs 2
envs: [communication]
algos: [ppo]
rewards: [edrd, uniform, team]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000"]
variants:
  - name: default
  - name: bc500
    args: [--bc-epochs, "500"]
    rewards: [team]
