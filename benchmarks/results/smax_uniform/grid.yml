algos:
- mappo
envs:
- smax-3m
exclude:
- algo: ppo
  reward: edrd
rewards:
- uniform
- edrd
seeds:
- 0
- 1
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
- args:
  - -params
  - edrd.dead_shares:drop
  - -n
  - '3000000'
  name: dropdead
- args:
  - -params
  - edrd.dead_shares:drop
  - -n
  - '2000000'
  name: dropdead2m
