# The recurrent pairs on spread and communication: RecurrentPPO (IPPO-LSTM) and rmappo (the paper's
# MAPPO-GRU, as an LSTM of 64), team reward vs EDRD, 3 seeds, the zoo budgets (about 3.6x slower than PPO).
#   python -m edrd_sb3.benchmark run benchmarks/grids/recurrent_mappo.yml -o bench/recurrent_mappo --jobs 2
envs: [spread, communication]
algos: [recurrent_ppo, rmappo]
rewards: [edrd, team]
seeds: [0, 1, 2]
train_args: [--verbose, "0", --save-freq, "500000"]
