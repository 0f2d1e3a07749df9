# PPO with one policy shared by all agents (IPPO-style), rl-zoo3 layout: one entry per env,
# `default` fills in what an env entry leaves out. Schedules: lin_<x> goes linearly from x to 0.
# The `edrd:` block sets the reward decomposition and the discriminator (see edrd_sb3/hyperparams.py
# for every key); `n_demos` follows the paper's Table 1.
default:
  policy: MlpPolicy
  n_envs: 16               # env copies; the VecEnv has n_envs * n_agents slots
  n_timesteps: 1000000     # agent-steps (summed over slots), as SB3 counts them
  n_steps: 128
  batch_size: 1536
  n_epochs: 10
  learning_rate: 3.0e-4
  gamma: 0.99
  gae_lambda: 0.95         # paper Table 4
  clip_range: 0.2
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 10.0      # paper Table 4
  normalize: {norm_obs: true, norm_reward: true}   # paper Table 4: feature and reward normalisation
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, ortho_init: true}   # paper: 2 fc layers of 64
  n_demos: 1000            # paper Table 1 (MPE)
  # Behaviour-cloning warm start on the demonstrations: off, because EDRD does better without it.
  # BC alone (benchmarks/spread_edrd_vs_team.py bc, spread): 0 epochs -66.3, 50 -38.0, 200 -33.2,
  # 500 -31.4 (7 s). Spread 5M, seed 0: EDRD -22.8 without BC, -24.6 after 500 epochs; the team
  # reward -48.4 without BC, -25.6 after it. After BC the discriminator cannot tell the policy from
  # the expert (shares uniform, EDRD = team reward); from scratch its shares carry the expert's
  # guidance. With --reward team, pass --bc-epochs 500.
  bc_epochs: 0
  # Timesteps of value-only training after BC (edrd_sb3.bc.CriticWarmupCallback). 100k changed the
  # spread 2M result by less than the noise (seeds 0/1: team -27.9/-30.6 -> -28.0/-30.5, EDRD
  # -28.5/-30.4 -> -27.8/-30.0), so it stays off.
  vf_warmup_steps: 0
  edrd:
    mode: edrd
    sign_aware: true
    bonus_coef: 0.0
    n_updates: 5
    batch_size: 256
    net_arch: [64, 64]
    learning_rate: 3.0e-4
    loss: least_squares
    # R1 gradient penalty on expert inputs. Without it D saturates (formation: D_agent ~1e-5) and the
    # shares turn into ratios of tiny numbers. Seed 0, same budget, 2 of 2 settings improved:
    # spread 5M (defaults above) EDRD -30.6 -> -25.2 (team -25.6); formation-32-0.15 2M 27.9 -> 41.6
    # (team 38.9). On spread it leaves D ~0.5 for expert and agent alike, i.e. near-uniform shares.
    # Spread 2M, seeds 0/1: team -27.9/-30.6; penalty 10 -28.5/-30.4, 1 -27.9/-29.6, 0.1 -29.5/-31.6
    # (noise is ~1). After BC the discriminator cannot tell the policy from the expert on spread at
    # all (benchmarks/discriminator_separation.py: AUC 0.50-0.53; 0.86 for random actions), so no
    # setting here gives the shares information to work with.
    grad_penalty: 10.0

spread:
  # 5M steps, 100 deterministic held-out episodes, per-agent return (expert -14.3, random -53.9):
  # defaults (no BC): EDRD seed 0 -22.8 +- 7.9, seed 1 -21.8 +- 6.7; --reward team seed 0 -48.4 +- 14.0,
  # seed 1 -35.7 +- 9.7 (about 17 min per run). With --bc-epochs 500, seed 0: EDRD -24.6 +- 7.6 (-25.2 under
  # load), team -25.6 +- 7.8; EDRD with grad_penalty 0 -30.6 +- 9.2.
  n_timesteps: 5000000

communication:
  # 5M steps, seed 0, no BC: EDRD -8.76 +- 8.70, team -9.92 +- 9.46 (expert -8.2, random -43.9;
  # about 25 min per run with two runs side by side). 1M steps after BC 500: EDRD -9.68, team -10.26.
  n_timesteps: 5000000

# Formation grid world (paper 5.4). Rollout length n_steps = 1.5 x map size (paper Table 7), 8 env
# copies (24 slots; the paper used 100), n_demos from paper Table 1. BC is off: 64-128 expert pairs
# from one or two episodes clone to 100% training accuracy and did not raise the return.
# Measured with grad_penalty 0 (2M steps, --bc-epochs 0, team return R0 of 50 deterministic episodes):
# formation-32-0.15 seed 0: team 38.9 +- 12.1, EDRD 27.9 +- 10.8 (grad_penalty 10: 41.6), success 0% for all;
# formation-64-0.15 seed 0: team 56.3 (success 0%), EDRD 103.1 (success 48%, formation loss 0.87 vs 8.9);
# seed 1: team 45.2, EDRD 45.7 (success 0% both). With the grad_penalty 10 default, 64-0.15 seed 0 gave
# EDRD 50.2 (success 0%): the penalty helped at 32 and hurt at 64 on one seed each; more seeds needed.
formation-32-0.05: &formation32
  n_envs: 8
  n_timesteps: 2000000
  n_steps: 48
  batch_size: 384
  n_demos: 64
  bc_epochs: 0

formation-32-0.15: *formation32

formation-64-0.15:
  n_envs: 8
  n_timesteps: 5000000
  n_steps: 96
  batch_size: 768
  n_demos: 128
  bc_epochs: 0

formation-128-0.15:
  n_envs: 8
  n_timesteps: 10000000
  n_steps: 192
  batch_size: 1536
  n_demos: 256
  bc_epochs: 0
