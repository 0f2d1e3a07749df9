algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- team
seeds:
- 0
- 2
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args: []
  name: default
