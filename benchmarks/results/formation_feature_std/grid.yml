algos:
- rmappo
envs:
- formation-32-0.05
rewards:
- edrd
seeds:
- 0
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
variants:
- args:
  - -params
  - edrd.min_feature_std:1.0
  name: fstd1
