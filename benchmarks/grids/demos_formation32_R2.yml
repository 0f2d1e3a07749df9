# Issue 47 screening ladder, first rung: do demonstrations help where the team reward carries no signal?
# formation-32x32-0.05 with the sparse preset R2 (success 0 for MAPPO + team and EDRD at 3 seeds each:
# formation_fig7_32), rmappo at the zoo entry (2M steps, 64 demonstration pairs), one seed per mechanism first.
# The demonstration baseline is the BC warm start with the team reward (bc); the
# mechanisms (edrd_sb3/sb3/roll_in.py, edrd_sb3/sb3/demo_loss.py, reward mode potential) keep the team reward, no BC warm start.
#   python -m edrd_sb3.benchmark run benchmarks/grids/demos_formation32_R2.yml -o bench/demos_formation32_R2 --jobs 2
#   python -m edrd_sb3.benchmark report bench/demos_formation32_R2 --score success --curve-metric success
envs: [formation-32-0.05]
algos: [rmappo]
rewards: [potential, team, uniform]
seeds: [0]
train_args: [--verbose, "0", --save-freq, "500000", --env-kwargs, "park_on_goal:True", "reward_preset:R2"]
variants:
  # the baseline at the same budget: MAPPO + team, no demonstrations
  - {name: team, rewards: [team], args: []}
  - {name: bc, rewards: [team], args: [--bc-epochs, "100"]}
  # potential-based shaping: R kept, plus gamma * D(o') - D(o) of a state-only discriminator (reward mode potential)
  - {name: shaped, rewards: [potential], args: [-params, "edrd.shaping_coef:1.0"]}
  # roll-in: the ECBS expert plays the first 0..h steps of each training episode, h from its mean episode length
  - {name: rollin, rewards: [team], args: [-params, "roll_in.enabled:True"]}
  # demonstration loss: coef 1 decaying linearly to 0 at half the run
  - {name: kick, rewards: [team], args: [-params, "demo_loss.coef:1.0"]}
  - {name: rollin_kick, rewards: [team], args: [-params, "roll_in.enabled:True", "demo_loss.coef:1.0"]}
  # the demonstration loss on top of the BC warm start, and held at its weight the whole run
  - {name: bc_kick, rewards: [team], args: [--bc-epochs, "100", -params, "demo_loss.coef:1.0"]}
  - {name: kick_const, rewards: [team], args: [-params, "demo_loss.coef:1.0", "demo_loss.decay:constant", "demo_loss.until:1.0"]}
  # the additive form of the paper's D: R / n + eta_t zeta_i, eta fading linearly from 0.1 to 0 at half the run
  - {name: additive, rewards: [uniform], args: [-params, "edrd.bonus_coef:0.1", "edrd.bonus_decay:linear", "edrd.bonus_until:0.5"]}
