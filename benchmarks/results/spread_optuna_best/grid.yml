algos:
- ppo
envs:
- spread
exclude:
- reward: uniform
  seed: 3
- reward: uniform
  seed: 4
rewards:
- edrd
- uniform
- team
seeds:
- 0
- 1
- 2
- 3
- 4
train_args:
- --verbose
- '0'
- --save-freq
- '500000'
- -params
- batch_size:3072
- clip_range:0.1
- ent_coef:6.132914514572491e-08
- gae_lambda:0.98
- gamma:0.95
- learning_rate:0.002268520396215285
- max_grad_norm:10.0
- n_epochs:3
- n_steps:256
- vf_coef:0.36052356570643107
- edrd.bonus_coef:0.0
- edrd.grad_penalty:10.0
- edrd.label_smoothing:0.25
- edrd.learning_rate:0.0005771114485101607
- edrd.loss:'least_squares'
- edrd.n_updates:20
- edrd.sign_aware:True
variants:
- args: []
  name: optuna16
- args:
  - --bc-epochs
  - '500'
  name: optuna16-bc500
  rewards:
  - team
