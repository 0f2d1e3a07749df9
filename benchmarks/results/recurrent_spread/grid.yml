algos:
- recurrent_ppo
- rmappo
envs:
- spread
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
