"""Training throughput with EDRD vs plain team reward, same pipeline, same process, interleaved.

    python benchmarks/throughput.py --algo ppo
    python benchmarks/throughput.py --algo recurrent_ppo

Both models see the same VecEnv chain (make_vec_env -> EDRDRewardWrapper -> algo); the baseline
uses ``mode="team"`` (the wrapper passes rewards through, the callback trains nothing). Chunks of
``--chunk`` timesteps alternate between the two models so machine noise hits both alike; the
ratio of median steps/s is what to read (absolute numbers drift on shared machines).

Results: docs/results.md#throughput
"""

import argparse
import sys
import time

import numpy as np
import torch as th
from sb3_contrib import RecurrentPPO
from stable_baselines3 import PPO

from edrd_sb3 import EDRDCallback, EDRDRewardWrapper, collect_demonstrations, make_vec_env


def build(mode: str, algo: str, n_envs: int, n_steps: int, demos, seed: int):
    venv, _ = make_vec_env("spread", n_envs=n_envs, seed=seed)
    venv = EDRDRewardWrapper(venv, demos, mode=mode)
    if algo == "ppo":
        model = PPO("MlpPolicy", venv, n_steps=n_steps, batch_size=n_steps * venv.num_envs // 4, seed=seed)
    else:
        model = RecurrentPPO(
            "MlpLstmPolicy", venv, n_steps=n_steps, batch_size=n_steps * venv.num_envs // 4,
            policy_kwargs=dict(lstm_hidden_size=64), seed=seed,
        )
    return model, EDRDCallback()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--algo", choices=["ppo", "recurrent_ppo"], default="ppo")
    parser.add_argument("--n-envs", type=int, default=16, help="env copies (slots = 3 x n_envs)")
    parser.add_argument("--n-steps", type=int, default=128)
    parser.add_argument("--chunks", type=int, default=6, help="timed chunks per mode")
    parser.add_argument("--rollouts-per-chunk", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    th.set_num_threads(args.threads)

    demos = collect_demonstrations("spread", 1000, seed=args.seed, progress=False)
    models = {mode: build(mode, args.algo, args.n_envs, args.n_steps, demos, args.seed) for mode in ("team", "edrd")}
    chunk = args.rollouts_per_chunk * args.n_steps * args.n_envs * 3
    for model, callback in models.values():  # warm-up (first rollout, lazy initialisation)
        model.learn(args.n_steps * args.n_envs * 3, callback=callback)
    rates = {mode: [] for mode in models}
    for _ in range(args.chunks):
        for mode, (model, callback) in models.items():
            start = time.perf_counter()
            model.learn(chunk, callback=callback, reset_num_timesteps=False)
            rates[mode].append(chunk / (time.perf_counter() - start))
    team, edrd = np.median(rates["team"]), np.median(rates["edrd"])
    print(f"command: python {' '.join(sys.argv)}")
    print(f"algo={args.algo} env=spread slots={args.n_envs * 3} n_steps={args.n_steps} chunk={chunk} steps x {args.chunks} "
          f"chunks per mode, torch threads={args.threads}")
    for mode in models:
        print(f"  {mode:>4}: median {np.median(rates[mode]):8.0f} steps/s  (chunks: {', '.join(f'{r:.0f}' for r in rates[mode])})")
    print(f"  ratio edrd/team = {edrd / team:.3f}")


if __name__ == "__main__":
    main()
