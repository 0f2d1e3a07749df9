algos:
- mappo
- ppo
envs:
- smax-3m
- smax-2s3z
- smax-8m
exclude:
- algo: ppo
  reward: edrd
rewards:
- edrd
- team
seeds:
- 0
- 1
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
