# A2C with one shared policy; same conventions as ppo.yml.
default:
  policy: MlpPolicy
  n_envs: 16
  n_timesteps: 1000000
  n_steps: 25              # one MPE episode per rollout (paper Table 6 buffer length)
  learning_rate: 7.0e-4
  gamma: 0.99
  gae_lambda: 0.95
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 10.0
  normalize: {norm_obs: true, norm_reward: true}
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh}
  n_demos: 1000
  bc_epochs: 0
  edrd:
    mode: edrd
    sign_aware: true
    bonus_coef: 0.0
    n_updates: 5
    batch_size: 256
    net_arch: [64, 64]
    learning_rate: 3.0e-4
    loss: least_squares

spread:
  n_timesteps: 2000000

communication:
  n_timesteps: 2000000
