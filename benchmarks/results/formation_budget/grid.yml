algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- team
seeds:
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- -n
- '4000000'
variants:
- args: []
  name: n4m
  rewards:
  - team
- args:
  - -params
  - n_demos:640
  name: n4m_demos640
  rewards:
  - edrd
