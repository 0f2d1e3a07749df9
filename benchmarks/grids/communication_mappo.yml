# Communication (speaker-listener) with MAPPO (PPO + centralised critic, mappo.yml), EDRD vs the team
# reward, 3 seeds, the zoo budget (5M). IPPO's rows are communication_main.yml (same PPO settings:
# mappo.yml's communication entry differs from ppo.yml's only in the critic).
#   python -m edrd_sb3.benchmark run benchmarks/grids/communication_mappo.yml -o bench/communication_mappo --jobs 2
#   python -m edrd_sb3.benchmark report bench/communication_mappo benchmarks/results/communication_main
envs: [communication]
algos: [mappo]
rewards: [edrd, team]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000"]
