algos:
- rmappo
envs:
- formation-32-0.05
rewards:
- team
seeds:
- 1
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args:
  - --env-kwargs
  - goal_reward:50
  name: g50
