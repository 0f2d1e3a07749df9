algos:
- rmappo
envs:
- formation-64-0.15
rewards:
- team
seeds:
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '1000000'
variants:
- args:
  - -params
  - demo_loss.coef:1.0
  name: kick
  rewards:
  - team
