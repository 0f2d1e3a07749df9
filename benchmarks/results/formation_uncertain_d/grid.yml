algos:
- rmappo
envs:
- formation-32-0.15
rewards:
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
variants:
- args:
  - -params
  - edrd.label_smoothing:0.25
  name: smooth25
- args:
  - -params
  - edrd.grad_penalty:100.0
  name: gp100
- args:
  - -params
  - edrd.n_updates:1
  name: upd1
- args:
  - -params
  - n_demos:640
  name: demos640
- args:
  - -params
  - edrd.grad_penalty:300.0
  name: gp300
- args:
  - -params
  - edrd.grad_penalty:100.0
  - edrd.label_smoothing:0.25
  name: gp100_smooth25
- args:
  - -params
  - edrd.uniform_mix:0.5
  name: mix50
- args:
  - -params
  - n_demos:640
  - --env-kwargs
  - park_on_goal:True
  name: demos640_park
