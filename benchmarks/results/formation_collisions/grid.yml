algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- uniform
seeds:
- 1
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args: []
  name: default
- args:
  - -params
  - edrd.sign_aware:false
  name: eq20
  rewards:
  - edrd
