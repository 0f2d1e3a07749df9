# sb3-contrib RecurrentPPO (LSTM) with one shared policy. The paper's network (appendix Tables 5-7)
# is one recurrent layer of 64 units between 64-unit fc layers; sb3-contrib only has LSTMs, so
# lstm_hidden_size is 64. Slower than PPO on CPU (measured: docs/results.md#throughput).
default:
  policy: MlpLstmPolicy
  n_envs: 16
  n_timesteps: 1000000
  n_steps: 128
  batch_size: 1536
  n_epochs: 10
  learning_rate: 3.0e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 10.0
  normalize: {norm_obs: true, norm_reward: true}
  policy_kwargs: {net_arch: [64], lstm_hidden_size: 64, n_lstm_layers: 1, activation_fn: tanh, enable_critic_lstm: true}
  n_demos: 1000

spread:
  n_timesteps: 2000000

communication:
  n_timesteps: 2000000
