algos:
- ppo
envs:
- spread
rewards:
- edrd
seeds:
- 0
- 1
- 2
train_args:
- -n
- '2000000'
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args:
  - -params
  - n_demos:10
  n_demos: 10
  name: n10
- args:
  - -params
  - n_demos:100
  n_demos: 100
  name: n100
- args:
  - -params
  - n_demos:1000
  n_demos: 1000
  name: n1000
- args:
  - -params
  - n_demos:10000
  n_demos: 10000
  name: n10000
