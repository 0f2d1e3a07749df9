algos:
- rmappo
envs:
- formation-32-0.05
rewards:
- team
- edrd
seeds:
- 0
- 1
- 2
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --env-kwargs
- park_on_goal:True
variants:
- args:
  - --env-kwargs
  - reward_preset:R1
  name: R1
- args:
  - --env-kwargs
  - reward_preset:R3
  name: R3
- args:
  - --env-kwargs
  - reward_preset:R2
  name: R2
