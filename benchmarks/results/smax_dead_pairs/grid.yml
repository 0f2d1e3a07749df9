algos:
- mappo
envs:
- smax-3m
rewards:
- edrd
seeds:
- 0
- 2
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --final-eval-episodes
- '32'
variants:
- args:
  - -params
  - edrd.dead_expert_pairs:normalise_only
  name: normalise_only
- args:
  - -params
  - edrd.dead_expert_pairs:train_only
  name: train_only
