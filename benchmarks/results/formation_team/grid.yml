algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- team
seeds:
- 2
- 0
- 1
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args: []
  name: default
