algos:
- mappo
envs:
- smax-3m
rewards:
- edrd
seeds:
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- --final-eval-episodes
- '32'
variants:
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
  - edrd.min_feature_std:1.0
  name: fstd1
