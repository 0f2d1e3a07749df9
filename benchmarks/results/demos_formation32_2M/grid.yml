algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- potential
- team
- uniform
seeds:
- 1
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --env-kwargs
- park_on_goal:True
variants:
- args:
  - -params
  - demo_loss.coef:1.0
  name: kick
  rewards:
  - team
