algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- team
- edrd
seeds:
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --env-kwargs
- n_maps:100000
variants:
- args: []
  name: fresh
  rewards:
  - team
- args:
  - -params
  - edrd.grad_penalty:100.0
  - edrd.label_smoothing:0.25
  name: fresh_gp100_smooth25
  rewards:
  - edrd
