"""
Ship a trained run's final model as the built-in expert of its env (edrd_sb3/experts/trained/).

Copies ``<env>.zip`` and its VecNormalize statistics and writes ``<env>.yml``: the command that trained
it, the commit, the budget and wall time, and its final evaluation (episodes, mean team return and
every metric, e.g. SMAX's win rate). ``collect`` and ``train`` then use it when no ``--expert`` is given
for an env whose spec names a factory of ``edrd_sb3/sb3/trained_experts.py``.

    python benchmarks/ship_expert.py bench/smax/expert/mappo/smax-3m_1
"""

import argparse
import datetime
import os
import shlex
import shutil

import yaml

from edrd_sb3.core.atomic import atomic_write_text
from edrd_sb3.sb3.trained_experts import TRAINED_EXPERTS_DIR
from edrd_sb3.zoo.runs import RunPaths


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="the run folder (holds args.yml, summary.yml and <env>.zip)")
    parser.add_argument("--dest", default=TRAINED_EXPERTS_DIR)
    args = parser.parse_args()

    saved = RunPaths(args.run, "").read_args()
    paths = RunPaths(args.run, saved["env"])
    with open(paths.summary) as f:
        summary = yaml.safe_load(f)
    if summary.get("interrupted"):
        raise SystemExit(f"{args.run} was interrupted: ship a finished run.")
    env = saved["env"]
    os.makedirs(args.dest, exist_ok=True)
    shutil.copyfile(paths.final_model, os.path.join(args.dest, f"{env}.zip"))
    statistics = paths.vecnormalize_of(paths.final_model)
    if statistics is not None:
        shutil.copyfile(statistics, os.path.join(args.dest, f"{env}_vecnormalize.pkl"))
    with open(paths.command) as f:
        command = shlex.split(f.read().strip())
    if os.path.basename(command[0]).startswith("python"):
        command[0] = "python"  # not this machine's interpreter path
    card = {
        "env": env,
        "algo": summary["algo"],
        "reward": summary["reward"],
        "seed": summary["seed"],
        "command": shlex.join(command),
        "commit": summary.get("commit"),
        "n_timesteps": summary["num_timesteps"],
        "wall_time_s": summary.get("wall_time_s"),
        "evaluation": {
            "episodes": summary.get("final_eval_episodes"),
            "mean_team_return": summary.get("final_mean_team_return"),
            **{name: value["mean"] for name, value in (summary.get("final_metrics") or {}).items()},
        },
        "shipped": datetime.date.today().isoformat(),
    }
    atomic_write_text(os.path.join(args.dest, f"{env}.yml"), yaml.safe_dump(card, sort_keys=False))
    print(f"Shipped {paths.final_model} as the {env} expert in {args.dest}:")
    print(yaml.safe_dump(card, sort_keys=False))


if __name__ == "__main__":
    main()
