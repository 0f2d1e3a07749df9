"""Tuning runs behind the zoo defaults for spread (and communication).

Two parts, run one at a time (the machine has 2 shared cores):

``python benchmarks/spread_edrd_vs_team.py bc --epochs 0 50 200 500``
    Behaviour cloning only (no RL): held-out action accuracy and the deterministic per-agent
    return of the cloned policy, for each epoch count. Chooses the zoo's ``bc_epochs``.

``python benchmarks/spread_edrd_vs_team.py compare -n 1000000 --variant team:--reward,team --variant edrd:``
    Trains each variant with ``python -m edrd_sb3.train`` (same seed, budget, demos) one after the
    other and prints a table of the final deterministic evaluation. A variant is
    ``name:arg1,arg2,...`` (extra train arguments, comma separated).

Measured (seed 0, final model, 100 deterministic episodes from seed 10000, per-agent return on
spread; scripted expert -14.5, random -53):

- BC only, 1000 demos: 0 epochs -66.3, 50 -38.0, 200 -33.2, 500 -31.4.
- 1M steps after BC 500: team -30.5, EDRD -30.5, EDRD + bonus 0.3 + 20 disc. updates -31.3,
  lr 1e-4 / ent 0: team -31.9, EDRD with a sharp BCE discriminator (40 updates, lr 1e-3) -32.1.
- 5M steps, BC 500 (the zoo default until BC was switched off): EDRD -30.6 (grad_penalty 0),
  -24.6 (grad_penalty 10), team -25.6.
- 5M steps, no BC (the zoo default now; ``python -m edrd_sb3.train --algo ppo --env spread --seed S
  [--reward team]``): EDRD seed 0 -22.8, seed 1 -21.8; team seed 0 -48.4, seed 1 -35.7.

2M steps, seeds 0 and 1 (``compare -n 2000000 --seed S --variant ...``; about 7 min per run):

================================  ==============  ==============
variant                           seed 0          seed 1
================================  ==============  ==============
team (BC 500)                     -27.87          -30.64
EDRD, grad_penalty 10 (default)   -28.51          -30.36
EDRD, grad_penalty 1              -27.92          -29.57
EDRD, grad_penalty 0.1            -29.53          -31.64
team + vf_warmup_steps 100000     -28.00          -30.52
EDRD + vf_warmup_steps 100000     -27.83          -30.02
team, --bc-epochs 0               -41.77          -58.41
EDRD, --bc-epochs 0               -31.99          -50.16
================================  ==============  ==============

With the BC warm start every variant ties (within ~1). Without it EDRD is 8-10 ahead on both
seeds: ``benchmarks/discriminator_separation.py`` shows why. Against the team-trained policy from
scratch the discriminator separates well (AUC 0.91, blame shares vary by +-0.09 within a team);
against a BC policy or anything trained after BC it is blind (AUC 0.50-0.53), so the shares are
uniform and EDRD is the team reward. BC and EDRD bring the same expert knowledge, once.
"""

import argparse
import json
import time
from typing import Any, Dict, List, Sequence

import numpy as np
import torch as th


def bc_sweep(args: argparse.Namespace) -> List[Dict[str, Any]]:
    from stable_baselines3.common.vec_env import VecNormalize

    from edrd_sb3 import EDRDRewardWrapper, collect_demonstrations, load_demonstrations, make_vec_env
    from edrd_sb3.zoo import hyperparams as hp
    from edrd_sb3.sb3.behavior_cloning import behavior_clone
    from edrd_sb3.sb3.team_evaluation import evaluate_team_policy

    th.set_num_threads(1)
    params = hp.load_hyperparams(args.algo, args.env, overrides=hp.parse_overrides(args.hyperparams))
    if args.demos:
        demos = load_demonstrations(args.demos)
    else:
        demos = collect_demonstrations(args.env, int(params["n_demos"]), seed=args.seed, progress=False)
    rows = []
    for epochs in args.epochs:
        venv, layout = make_vec_env(args.env, n_envs=int(params["n_envs"]), seed=args.seed)
        venv = VecNormalize(EDRDRewardWrapper(venv, demos, layout=layout, mode="team"), **hp.normalize_kwargs(params))
        model = hp.algo_class(args.algo)(params["policy"], venv, seed=args.seed, device="cpu", **hp.algo_kwargs(args.algo, params))
        start = time.time()
        result = behavior_clone(
            model, demos, epochs, batch_size=params["bc"]["batch_size"], learning_rate=params["bc"]["learning_rate"],
            vec_normalize=venv, seed=args.seed,
        )
        seconds = time.time() - start
        returns = evaluate_team_policy(model, args.env, n_episodes=args.episodes, seed=10_000, vecnormalize=venv)["team_return"]
        row = {
            "epochs": epochs,
            "val_accuracy": result.val_accuracy,
            "nll": result.train_loss,
            "return_mean": float(returns.mean()),
            "return_std": float(returns.std()),
            "bc_seconds": round(seconds, 1),
        }
        print(json.dumps(row), flush=True)
        rows.append(row)
        venv.close()
    return rows


def compare(args: argparse.Namespace) -> List[Dict[str, Any]]:
    from edrd_sb3 import train

    rows = []
    for variant in args.variant:
        name, _, extra = variant.partition(":")
        argv = ["--algo", args.algo, "--env", args.env, "--seed", str(args.seed), "-f", args.log_folder, "--verbose", "0"]
        if args.n_timesteps:
            argv += ["-n", str(args.n_timesteps)]
        if args.demos:
            argv += ["--demos", args.demos]
        argv += [a for a in extra.split(",") if a]
        print(f"== {name}: python -m edrd_sb3.train {' '.join(argv)}", flush=True)
        summary = train.main(argv)
        row = {"variant": name, **{k: summary.get(k) for k in (
            "final_mean_team_return", "final_std_team_return", "best_mean_team_return", "num_timesteps",
            "wall_time_s", "timesteps_per_s", "bc_val_accuracy", "discriminator_d_expert", "discriminator_d_agent",
            "run_folder")}}
        print(json.dumps(row), flush=True)
        rows.append(row)
    print("\nvariant                 final return (100 ep.)   wall s")
    for row in rows:
        print(f"{row['variant']:22s} {row['final_mean_team_return']:8.2f} +- {row['final_std_team_return']:5.2f}   {row['wall_time_s']:8.0f}")
    return rows


def main(argv: Sequence[str] = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    for name in ("bc", "compare"):
        p = sub.add_parser(name)
        p.add_argument("--algo", default="ppo")
        p.add_argument("--env", default="spread")
        p.add_argument("--seed", type=int, default=0)
        p.add_argument("--demos", default=None, help="demonstrations .npz (default: collect the zoo's n_demos)")
    bc = sub.choices["bc"]
    bc.add_argument("--epochs", type=int, nargs="+", default=[0, 50, 200, 500])
    bc.add_argument("--episodes", type=int, default=100)
    bc.add_argument("-params", "--hyperparams", nargs="+", action="extend", default=[])
    cmp_ = sub.choices["compare"]
    cmp_.add_argument("-n", "--n-timesteps", type=int, default=None)
    cmp_.add_argument("-f", "--log-folder", default="logs/benchmarks")
    cmp_.add_argument("--variant", action="append", required=True, help="name:extra,train,args")
    args = parser.parse_args(argv)
    np.set_printoptions(precision=3)
    (bc_sweep if args.command == "bc" else compare)(args)


if __name__ == "__main__":
    main()
