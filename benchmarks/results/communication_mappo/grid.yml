algos:
- mappo
envs:
- communication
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
variants:
- args: []
  name: default
