batch_size: 3072
bc:
  batch_size: 256
  learning_rate: 0.001
  val_fraction: 0.1
bc_epochs: 0
central_state: true
chunk_length: 0
clip_range: 0.1
clip_range_vf: 0.2
edrd:
  batch_size: 256
  bonus_coef: 0.0
  buffer_size: 200000
  grad_penalty: 10.0
  label_smoothing: 0.25
  learning_rate: 0.0005771114485101607
  loss: least_squares
  max_grad_norm: 1.0
  mode: edrd
  n_updates: 20
  net_arch:
  - 64
  - 64
  sign_aware: true
  team_reduction: mean
  train_every: 1
ent_coef: 6.132914514572491e-08
gae_lambda: 0.98
gamma: 0.95
learning_rate: 0.002268520396215285
max_grad_norm: 10.0
n_demos: 1000
n_envs: 16
n_epochs: 3
n_steps: 256
n_timesteps: 2000000
normalize:
  norm_obs: true
  norm_reward: true
policy: RecurrentCentralCriticPolicy
policy_kwargs:
  activation_fn: tanh
  enable_critic_lstm: true
  lstm_hidden_size: 64
  n_lstm_layers: 1
  net_arch:
  - 64
  - 64
vf_coef: 0.36052356570643107
vf_warmup_steps: 0
