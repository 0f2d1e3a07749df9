"""Learning curves of the true team return, several runs or reward modes in one PNG.

``python -m edrd_sb3.plot -f logs --algo ppo --env spread [--exp-ids 1 2 3] [--group-by reward] -o curves.png``
reads each run's ``evaluations.npz`` (written by :class:`~edrd_sb3.sb3.team_evaluation.TeamEvalCallback`):
the mean team return over the evaluation episodes against model timesteps. Runs of one group
(same reward mode from ``args.yml``, same algo, ...) are seeds: the line is their mean and the
band mean +- std. A run without ``evaluations.npz`` falls back to its training ``monitor.csv``
(rolling mean of the team return per team episode), labelled as such. Train's final evaluation
(``summary.yml``'s ``final_mean_team_return`` +- ``final_std_team_return``, on more held-out
episodes than the periodic ones) is drawn as its own marker with its error bar.
"""

import argparse
import csv
import os
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.core.atomic import atomic_path
from edrd_sb3.envs.registry import import_env_modules, make_parallel_env
from edrd_sb3.zoo.errors import run_cli
from edrd_sb3.zoo.runs import RunPaths, find_run, read_run_yaml, run_env_kwargs, run_ids

GROUP_BY = ("reward", "algo", "none")
MONITOR_SUFFIX = ", training monitor"
SUMMARY_FILE = "summary.yml"  # train's summary in the run folder (older runs have none)


@dataclass
class Curve:
    """One run's curve: x in model timesteps, y the team return."""

    run_id: int
    algo: str
    timesteps: np.ndarray
    team_return: np.ndarray
    source: str  # "evaluations" or "monitor"
    reward: Optional[str]
    final: Optional[Tuple[float, float, float]] = None  # train's final evaluation: (timesteps, mean, std)


def final_evaluation(paths: RunPaths, last_timesteps: float) -> Optional[Tuple[float, float, float]]:
    """
    Train's final evaluation of a run, ``(timesteps, mean, std)`` of the team return, from
    ``summary.yml`` in the run folder; ``None`` when the file or its numbers are missing.

    :param paths: the run folder
    :param last_timesteps: where to draw it when the summary gives no ``num_timesteps``
    """
    summary = read_run_yaml(os.path.join(paths.root, SUMMARY_FILE))
    mean, std = summary.get("final_mean_team_return"), summary.get("final_std_team_return")
    if not isinstance(mean, (int, float)):
        return None
    steps = summary.get("num_timesteps")
    return (
        float(steps) if isinstance(steps, (int, float)) else float(last_timesteps),
        float(mean),
        float(std) if isinstance(std, (int, float)) else 0.0,
    )


def run_reward_mode(paths: RunPaths) -> Optional[str]:
    """
    The reward mode of a run: ``reward`` in ``args.yml`` (the ``--reward`` flag), else the resolved
    ``edrd.mode`` (or a top-level ``reward``) in ``config.yml``; ``None`` when neither says.
    """
    mode = paths.read_args().get("reward")
    if mode is None:
        config = paths.read_config()
        edrd = config.get("edrd")
        mode = edrd.get("mode") if isinstance(edrd, dict) else None
        mode = config.get("reward") if mode is None else mode
    return None if mode is None else str(mode)


def n_agents_of(env: str, paths: RunPaths) -> int:
    """Agents per team of ``env`` (to turn monitor team-steps into model timesteps); 1 if unknown."""
    try:
        saved = paths.read_args()
        import_env_modules(saved.get("imports") or [])
        par_env = make_parallel_env(str(saved.get("env") or env), run_env_kwargs(paths))
    except (KeyError, TypeError, ValueError):
        return 1
    n_agents = len(par_env.possible_agents)
    par_env.close()
    return n_agents


def load_monitor(path: str) -> Tuple[np.ndarray, np.ndarray]:
    """Team return and length of every team episode of a ``TeamVecMonitor`` CSV."""
    with open(path, encoding="utf-8") as file:
        lines = [line for line in file if not line.startswith("#")]
    rows = list(csv.DictReader(lines))
    if not rows:
        raise ValueError(f"{path} holds no finished episode yet.")
    return np.array([float(r["r"]) for r in rows]), np.array([int(float(r["l"])) for r in rows])


def load_curve(paths: RunPaths, run_id: int, algo: str, env: str, window: int = 100) -> Curve:
    """
    A run's learning curve from ``evaluations.npz`` (mean over evaluation episodes), or else
    from ``monitor.csv``: rolling mean over ``window`` team episodes, x = team steps so far times
    the agents per team (the model's timesteps count agent slots).
    """
    reward = run_reward_mode(paths)
    if os.path.isfile(paths.evaluations):
        with np.load(paths.evaluations, allow_pickle=False) as data:
            if "timesteps" not in data or "results" not in data:
                raise ValueError(f"{paths.evaluations} lacks 'timesteps'/'results'; was it written by TeamEvalCallback?")
            timesteps = np.asarray(data["timesteps"], dtype=np.float64)
            results = np.asarray(data["results"], dtype=np.float64).reshape(len(timesteps), -1)
        final = final_evaluation(paths, timesteps[-1] if len(timesteps) else 0.0)
        return Curve(run_id, algo, timesteps, results.mean(axis=1), "evaluations", reward, final)
    if os.path.isfile(paths.monitor):
        returns, lengths = load_monitor(paths.monitor)
        window = max(1, min(window, len(returns)))
        smooth = np.convolve(returns, np.ones(window) / window, mode="valid")
        steps = np.cumsum(lengths)[window - 1 :] * n_agents_of(env, paths)
        final = final_evaluation(paths, steps[-1] if len(steps) else 0.0)
        return Curve(run_id, algo, steps.astype(np.float64), smooth, "monitor", reward, final)
    raise FileNotFoundError(
        f"Run {paths.root} has neither evaluations.npz nor monitor.csv: train with --eval-freq > 0."
    )


def superseded_runs(runs: Dict[int, RunPaths]) -> Dict[int, int]:
    """``{run id: id of the run that continued it}`` among ``runs`` (``continues_run`` in ``args.yml``):
    a continued run's ``evaluations.npz`` starts with its predecessor's, so plotting both counts it twice."""
    by_root = {os.path.abspath(paths.root): run_id for run_id, paths in runs.items()}
    continued: Dict[int, int] = {}
    for run_id, paths in runs.items():
        parent = paths.read_args().get("continues_run")
        if parent is not None and os.path.abspath(parent) in by_root:
            continued[by_root[os.path.abspath(parent)]] = run_id
    return continued


def group_label(curve: Curve, group_by: str, several_algos: bool) -> str:
    """The legend entry a run belongs to."""
    run = f"{curve.algo} run {curve.run_id}" if several_algos else f"run {curve.run_id}"
    if group_by == "reward":
        label = curve.reward if curve.reward is not None else run
        if several_algos and curve.reward is not None:
            label = f"{curve.algo} {label}"
    elif group_by == "algo":
        label = curve.algo
    else:
        label = run
    return label + (MONITOR_SUFFIX if curve.source == "monitor" else "")


def aggregate(curves: Sequence[Curve]) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """
    Mean and std over the runs of one group, on a common x grid: the timesteps shared by all runs
    if they agree, else the shortest run's points inside the range every run covers (interpolated).
    """
    if all(np.array_equal(c.timesteps, curves[0].timesteps) for c in curves):
        x = curves[0].timesteps
        ys = np.stack([c.team_return for c in curves])
    else:
        lo = max(c.timesteps[0] for c in curves)
        hi = min(c.timesteps[-1] for c in curves)
        shortest = min(curves, key=lambda c: len(c.timesteps))
        x = shortest.timesteps[(shortest.timesteps >= lo) & (shortest.timesteps <= hi)]
        if len(x) == 0:
            x = np.array([lo, hi]) if hi >= lo else np.array([hi])
        ys = np.stack([np.interp(x, c.timesteps, c.team_return) for c in curves])
    return x, ys.mean(axis=0), ys.std(axis=0)


def aggregate_final(curves: Sequence[Curve]) -> Optional[Tuple[float, float, float]]:
    """The final evaluation of a group: one run's mean +- its std over episodes; several runs' mean
    +- std over seeds (as the band); ``None`` unless every run has one."""
    finals = [c.final for c in curves]
    if not finals or any(f is None for f in finals):
        return None
    steps, means, stds = (np.array(v, dtype=np.float64) for v in zip(*finals))
    if len(finals) == 1:
        return float(steps[0]), float(means[0]), float(stds[0])
    return float(steps.mean()), float(means.mean()), float(means.std())


def plot_curves(
    groups: Dict[str, List[Curve]], output: str, title: str, xlabel: str = "timesteps (agent slot steps)"
) -> str:
    """Draw one line (mean) and band (+- std over seeds) per group, save a PNG atomically."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as err:
        raise ImportError("Plotting needs matplotlib: pip install 'edrd_sb3[plots]' (or pip install matplotlib).") from err
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for label, curves in groups.items():
        x, mean, std = aggregate(curves)
        seeds = f"{len(curves)} seed{'s' if len(curves) > 1 else ''}"
        (line,) = ax.plot(x, mean, marker="o" if len(x) < 30 else None, markersize=3, label=f"{label} ({seeds})")
        if len(curves) > 1:
            ax.fill_between(x, mean - std, mean + std, color=line.get_color(), alpha=0.2, linewidth=0)
        final = aggregate_final(curves)
        if final is not None:
            spread = "std over episodes" if len(curves) == 1 else "std over seeds"
            ax.errorbar(
                [final[0]], [final[1]], yerr=[final[2]], color=line.get_color(), marker="D", markersize=6, capsize=4,
                linestyle="none", label=f"{label}: final evaluation ({final[1]:.1f} ± {final[2]:.1f}, {spread})",
            )
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("true team return (band: ± std over seeds)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    with atomic_path(output, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)
    return output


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
                curves.append(load_curve(paths, run_id, algo, args.env, window=args.window))
            except (ValueError, FileNotFoundError) as err:  # e.g. a run stopped before its first episode
                print(f"Skipping {paths.root}: {err}")
    if not curves:
        raise FileNotFoundError(f"No run of {', '.join(algos)} on {args.env} under {args.log_folder!r} has a curve to plot yet.")
    groups: Dict[str, List[Curve]] = {}
    for curve in curves:
        groups.setdefault(group_label(curve, args.group_by, len(algos) > 1), []).append(curve)
    if args.labels:
        if len(args.labels) != len(groups):
            raise ValueError(f"--labels got {len(args.labels)} labels for {len(groups)} curves: {list(groups)}.")
        groups = dict(zip(args.labels, groups.values()))
    title = args.title or f"{args.env}: true team return ({', '.join(algos)})"
    plot_curves(groups, args.output, title)
    print(f"Saved {len(groups)} curve(s) from {len(curves)} run(s) to {args.output}")
    return args.output


def cli() -> None:
    """Entry point: a mistake ends with one ``error:`` line and exit code 2 (``EDRD_TRACEBACK=1`` shows the traceback)."""
    run_cli(main, "python -m edrd_sb3.plot")


if __name__ == "__main__":
    cli()
