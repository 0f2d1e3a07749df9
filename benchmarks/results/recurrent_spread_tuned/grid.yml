algos:
- recurrent_ppo
- rmappo
envs:
- spread
rewards:
- edrd
- team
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
  - batch_size:3072
  - clip_range:0.1
  - ent_coef:6.132914514572491e-08
  - gae_lambda:0.98
  - gamma:0.95
  - learning_rate:0.002268520396215285
  - n_epochs:3
  - n_steps:256
  - vf_coef:0.36052356570643107
  - edrd.label_smoothing:0.25
  - edrd.learning_rate:0.0005771114485101607
  - edrd.n_updates:20
  name: optuna16
