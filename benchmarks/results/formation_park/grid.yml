algos:
- rmappo
- recurrent_ppo
envs:
- formation-32-0.15
- formation-32-0.05
- formation-64-0.15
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
- args: []
  name: team_park
  rewards:
  - team
- args: []
  name: edrd_park
  rewards:
  - edrd
