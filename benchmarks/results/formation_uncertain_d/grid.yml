algos:
- rmappo
envs:
- formation-32-0.15
rewards:
- edrd
seeds:
- 0
- 1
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
