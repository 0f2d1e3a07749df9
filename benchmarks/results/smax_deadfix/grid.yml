algos:
- mappo
envs:
- smax-3m
exclude:
- algo: ppo
  reward: edrd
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
- args: []
  name: default
