algo: ppo
attempts: 2
env: spread
error: train of spread-ppo-team-optuna16-bc500-s1 stopped on a signal (exit 143) after
  saving a snapshot
executor: local
final_mean_team_return: -23.946974270980032
n_demos: null
reward: team
run_folder: /work/bench/spread_optuna_best/spread-ppo-team-optuna16-bc500-s1/ppo/spread_2
seed: 1
status: done
updated: '2026-12-17T22:37:16Z'
variant: optuna16-bc500
variant_args:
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
- --bc-epochs
- '500'
wall_time_s: 290.0
