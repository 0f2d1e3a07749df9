# Does training rmappo on 16-step chunks (zoo key chunk_length, 2.2x faster early on formation) learn as
# well as on sb3-contrib's whole-episode sequences? rmappo + team reward on formation-32-0.15 at the zoo
# entry, against the archived whole-episode runs (benchmarks/results/formation_diagnosis,
# formation-32-0.15-rmappo-team-stable-s0/s1: the same configuration, trained before chunk_length existed).
#   python -m edrd_sb3.benchmark run benchmarks/grids/formation_chunks.yml -o bench/formation_chunks --jobs 2
#   python -m edrd_sb3.benchmark report bench/formation_chunks benchmarks/results/formation_diagnosis --curve-metric success
envs: [formation-32-0.15]
algos: [rmappo]
rewards: [team]
seeds: [0, 1]
# park_on_goal:False: measured before park became the default (its archive is park-off)
train_args: [--verbose, "0", --save-freq, "500000", --env-kwargs, "park_on_goal:False"]
variants:
  - name: chunk16
    args: [-params, "chunk_length:16"]
