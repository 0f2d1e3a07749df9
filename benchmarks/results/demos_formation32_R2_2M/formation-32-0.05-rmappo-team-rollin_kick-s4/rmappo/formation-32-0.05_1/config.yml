batch_size: 1152
bc:
  batch_size: 256
  learning_rate: 0.001
  val_fraction: 0.1
bc_epochs: 0
central_state: true
chunk_length: rollout
clip_range: 0.2
clip_range_vf: 0.2
demo_loss:
  batch_size: 256
  coef: 1.0
  decay: linear
  seq_length: 16
  until: 0.5
edrd:
  batch_size: 256
  bonus_coef: 0.0
  bonus_decay: constant
  bonus_until: 1.0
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
  shaping_coef: 1.0
  sign_aware: true
  team_reduction: mean
  train_every: 1
  train_until: null
  uniform_mix: 0.0
ent_coef: 0.01
env_kwargs:
  park_on_goal: true
  reward_preset: R2
gae_lambda: 0.95
gamma: 0.99
learning_rate: lin_3.0e-4
max_grad_norm: 0.5
n_demos: 64
n_envs: 32
n_epochs: 5
n_steps: 48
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
roll_in:
  enabled: true
  horizon: null
  stages: 10
  target: 0.5
  until: 0.75
vf_coef: 0.5
vf_warmup_steps: 0
