algos:
- rmappo
envs:
- formation-32-0.05
rewards:
- potential
- team
- uniform
seeds:
- 0
- 1
- 3
- 2
- 4
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --env-kwargs
- park_on_goal:True
- reward_preset:R2
variants:
- args:
  - -params
  - demo_loss.coef:1.0
  name: kick
  rewards:
  - team
- args:
  - --bc-epochs
  - '100'
  name: bc
  rewards:
  - team
- args: []
  name: team
  rewards:
  - team
- args:
  - --bc-epochs
  - '100'
  - -params
  - demo_loss.coef:1.0
  name: bc_kick
  rewards:
  - team
- args:
  - -params
  - roll_in.enabled:True
  - demo_loss.coef:1.0
  name: rollin_kick
  rewards:
  - team
