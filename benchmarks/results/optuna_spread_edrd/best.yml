# best of 20 trials of spread_edrd: trial 16, mean true team return -35.71
spread:
  batch_size: 3072
  clip_range: 0.1
  edrd:
    bonus_coef: 0.0
    grad_penalty: 10.0
    label_smoothing: 0.25
    learning_rate: 0.0005771114485101607
    loss: least_squares
    n_updates: 20
    sign_aware: true
  ent_coef: 6.132914514572491e-08
  gae_lambda: 0.98
  gamma: 0.95
  learning_rate: 0.002268520396215285
  max_grad_norm: 10.0
  n_epochs: 3
  n_steps: 256
  vf_coef: 0.36052356570643107
