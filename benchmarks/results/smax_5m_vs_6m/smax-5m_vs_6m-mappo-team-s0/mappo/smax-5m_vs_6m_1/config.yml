batch_size: 4000
bc:
  batch_size: 256
  learning_rate: 0.001
  val_fraction: 0.1
bc_epochs: 0
central_state: true
chunk_length: 0
clip_range: 0.2
edrd:
  batch_size: 256
  bonus_coef: 0.0
  buffer_size: 200000
  dead_expert_pairs: keep
  dead_shares: redistribute
  grad_penalty: 10.0
  label_smoothing: 0.0
  learning_rate: 0.0003
  loss: least_squares
  max_accuracy: null
  max_grad_norm: 1.0
  min_feature_std: 0.01
  mode: team
  n_updates: 5
  net_arch:
  - 64
  - 64
  sign_aware: true
  team_reduction: mean
  train_every: 1
  train_until: null
  uniform_mix: 0.0
ent_coef: 0.01
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
max_grad_norm: 10.0
n_demos: 845
n_envs: 8
n_epochs: 10
n_steps: 400
n_timesteps: 10000000
normalize:
  norm_obs: true
  norm_reward: true
policy: CentralCriticPolicy
policy_kwargs:
  activation_fn: tanh
  net_arch:
  - 64
  - 64
  ortho_init: true
vf_coef: 0.5
vf_warmup_steps: 0
