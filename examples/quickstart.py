"""Add EDRD to an existing SB3 script (the README example)."""

from stable_baselines3 import PPO

from edrd_sb3 import EDRDCallback, EDRDRewardWrapper, collect_demonstrations, make_vec_env

# 1. PettingZoo -> SuperSuit -> one parameter-shared SB3 VecEnv (16 copies x 3 agents = 48 slots)
venv, layout = make_vec_env("spread", n_envs=16, seed=0)

# 2. A few expert demonstrations (here from the built-in scripted expert; or load_demonstrations(path))
demos = collect_demonstrations("spread", n_demos=1000, seed=0)

# 3. Rewrite each agent's reward into its share alpha_i * R of the team reward
venv = EDRDRewardWrapper(venv, demos, layout=layout)

# 4. Stock PPO; the callback trains the discriminator at the end of every rollout
model = PPO("MlpPolicy", venv, n_steps=128, batch_size=1536, seed=0, verbose=1)
model.learn(total_timesteps=20_000, callback=EDRDCallback())
model.save("ppo_spread_edrd")
