# A2C with one shared policy; same conventions as ppo.yml (bc_epochs, vf_warmup_steps and edrd: use
# the code defaults, see docs/results.md#defaults-and-the-measurements-behind-them).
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

spread:
  n_timesteps: 2000000

communication:
  n_timesteps: 2000000
