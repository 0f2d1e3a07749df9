algos:
- ppo
envs:
- communication
rewards:
- edrd
- uniform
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
- args:
  - --bc-epochs
  - '500'
  name: bc500
  rewards:
  - team
