"""Learning curves of the true team return, several runs or reward modes in one PNG.

``python -m edrd_sb3.plot -f logs --algo ppo --env spread [--exp-ids 1 2 3] [--group-by reward] -o curves.png``
reads each run's ``evaluations.npz`` (written by :class:`~edrd_sb3.sb3.team_evaluation.TeamEvalCallback`):
the mean team return over the evaluation episodes against model timesteps. Runs of one group
(same reward mode from ``args.yml``, same algo, ...) are seeds: the line is their mean and the
band mean +- std. A run without ``evaluations.npz`` falls back to its training ``monitor.csv``
(rolling mean of the team return per team episode), labelled as such. Train's final evaluation
(``summary.yml``'s ``final_mean_team_return`` +- ``final_std_team_return``, on more held-out
episodes than the periodic ones) is drawn as its own marker with its error bar.

``--key edrd/d_agent`` draws a training statistic instead, from each run's ``progress.csv`` (SB3's logger,
one row per rollout, written whatever the verbosity): the discriminator's ``edrd/d_expert``, ``edrd/d_agent``,
``edrd/share_entropy``, PPO's ``train/entropy_loss``, ``train/approx_kl``, ``train/value_loss``, ... A wrong key
gets the list of the keys the run has.
"""

import argparse
from typing import Dict, List, Optional, Sequence


from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.envs.registry import import_env_modules
from edrd_sb3.zoo.curves import GROUP_BY, Curve, group_label, load_curve, load_progress_curve, plot_curves, superseded_runs
from edrd_sb3.zoo.errors import run_cli
from edrd_sb3.zoo.runs import find_run, run_ids

def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m edrd_sb3.plot", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-f", "--log-folder", default="logs", help="root of the run folders")
    parser.add_argument("--algo", nargs="+", required=True, help="algorithm folder(s), e.g. ppo (several: compare)")
    parser.add_argument(
        "--env", required=True,
        help="the env of the runs: registry name (spread), import path (my_pkg.my_module:make_env) or the env part of "
             "the run folders' names",
    )
    parser.add_argument(
        "--import", dest="imports", action="append", default=[], metavar="MODULE",
        help="import this module (which registers envs) first; the runs' own --import modules are imported anyway",
    )
    parser.add_argument("--exp-ids", type=int, nargs="*", default=None, help="run ids (default: every run)")
    parser.add_argument("--group-by", choices=GROUP_BY, default="reward",
                        help="runs with the same reward mode (args.yml 'reward') / algo are seeds of one curve")
    parser.add_argument("--labels", nargs="*", default=None, help="legend labels, one per curve in order")
    parser.add_argument("--key", default=None, metavar="COLUMN",
                        help="plot this progress.csv column (e.g. edrd/d_agent, train/entropy_loss) instead of the team return")
    parser.add_argument("--window", type=int, default=100, help="rolling mean window (team episodes) for monitor.csv")
    parser.add_argument("--title", default=None, help="figure title")
    parser.add_argument("-o", "--output", default="curves.png", help="output PNG")
    return parser


def main(argv: Optional[Sequence[str]] = None) -> str:
    args = make_parser().parse_args(argv)
    import_env_modules(args.imports)
    try:
        algos = list(dict.fromkeys(hp.canonical_algo(algo) for algo in args.algo))
    except hp.HyperparameterError as err:
        raise ValueError(str(err)) from None
    curves: List[Curve] = []
    missing_key: Optional[KeyError] = None
    for algo in algos:
        ids = args.exp_ids if args.exp_ids else run_ids(args.log_folder, algo, args.env)
        if not ids:
            find_run(args.log_folder, algo, args.env)  # raises with the command that creates a run
        runs = {run_id: find_run(args.log_folder, algo, args.env, run_id) for run_id in ids}
        continued = superseded_runs(runs)
        for run_id, paths in runs.items():
            if run_id in continued:
                print(f"{algo} run {run_id} was continued by run {continued[run_id]} (-i), whose curve includes it.")
                continue
            try:
                if args.key is None:
                    curves.append(load_curve(paths, run_id, algo, args.env, window=args.window))
                else:
                    curves.append(load_progress_curve(paths, run_id, algo, args.key))
            except (ValueError, FileNotFoundError, KeyError) as err:  # e.g. a run stopped before its first episode
                print(f"Skipping {paths.root}: {err.args[0] if isinstance(err, KeyError) else err}")
                missing_key = missing_key or (err if isinstance(err, KeyError) else None)
    if not curves and missing_key is not None:
        raise missing_key  # no run has it: the message lists the keys there are
    if not curves:
        raise FileNotFoundError(f"No run of {', '.join(algos)} on {args.env} under {args.log_folder!r} has a curve to plot yet.")
    groups: Dict[str, List[Curve]] = {}
    for curve in curves:
        groups.setdefault(group_label(curve, args.group_by, len(algos) > 1), []).append(curve)
    if args.labels:
        if len(args.labels) != len(groups):
            raise ValueError(f"--labels got {len(args.labels)} labels for {len(groups)} curves: {list(groups)}.")
        groups = dict(zip(args.labels, groups.values()))
    what = "true team return" if args.key is None else args.key
    title = args.title or f"{args.env}: {what} ({', '.join(algos)})"
    if args.key is None:
        plot_curves(groups, args.output, title)
    else:
        plot_curves(groups, args.output, title, ylabel=f"{args.key} (band: ± std over seeds)")
    print(f"Saved {len(groups)} curve(s) from {len(curves)} run(s) to {args.output}")
    return args.output


def cli() -> None:
    """Entry point: a mistake ends with one ``error:`` line and exit code 2 (``EDRD_TRACEBACK=1`` shows the traceback)."""
    run_cli(main, "python -m edrd_sb3.plot")


if __name__ == "__main__":
    cli()
