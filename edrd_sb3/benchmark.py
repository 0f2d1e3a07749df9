"""Benchmark grids of train runs and their report: ``python -m edrd_sb3.benchmark run|report|archive|tsne``.

``run [GRID.yml] -o <bench>``
    envs x algos x reward modes x variants x seeds of ``python -m edrd_sb3.train``, each cell a run
    folder ``<bench>/<cell>/<algo>/<env>_<id>/``; resumable (run the same command again). ``--jobs K``
    local processes or ``--ray-address host:port|auto|ray://host:port|local`` (extra ``cluster``; a cell
    whose node is lost is retried ``--max-retries`` times; Ray's messages go to ``<bench>/ray.log``).
``report <bench> [<bench> ...]``
    ``runs.csv``, ``report.md`` (mean / IQM with 95% CIs, P(EDRD > X); extra ``benchmark``) and PNGs;
    several folders (e.g. an archive in ``benchmarks/results/`` and new seeds) make one table.
``archive <bench> <dest>``
    Copy what ``report`` reads (summaries, arguments, curves; no models) to ``dest``, to commit it.
``tsne <run folder> [<run folder> ...]``
    Paper Fig. 8: t-SNE of the policies' (obs, one-hot action) pairs next to the demonstrations, and
    their energy distance to the demonstrations (extra ``analysis``).

The library code is in :mod:`edrd_sb3.zoo.benchmark` (grid, folder state, cell runner, archive, executors) and
:mod:`edrd_sb3.zoo.report`.
"""

import argparse
import os
import shlex
import sys
from typing import Any, Dict, Optional, Sequence, Tuple

from edrd_sb3.zoo import benchmark as bm
from edrd_sb3.zoo.errors import EXIT_SIGINT, MissingExtraError


def variant_rename(text: str) -> Tuple[str, str]:
    """``old=new`` of ``report --rename-variant``."""
    old, sep, new = text.partition("=")
    if not sep or not old.strip() or not new.strip():
        raise argparse.ArgumentTypeError(f"{text!r}: write OLD=NEW, e.g. team_park=R0")
    return old.strip(), new.strip()


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m edrd_sb3.benchmark", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run (or continue) a grid of train runs")
    run.add_argument("grid", nargs="?", default=None, help="YAML grid file (e.g. benchmarks/grids/spread_main.yml)")
    run.add_argument("-o", "--output", required=True, help="benchmark folder (one sub-folder per cell)")
    run.add_argument("--env", nargs="+", default=None, help="envs (override the grid file's)")
    run.add_argument("--algo", nargs="+", default=None, help="algorithms (default: ppo)")
    run.add_argument("--reward", nargs="+", default=None, help="reward modes, e.g. edrd uniform team gail")
    run.add_argument("--seeds", nargs="+", type=int, default=None, help="seeds, e.g. 0 1 2 3 4")
    run.add_argument("--variant", action="append", default=None, metavar="NAME=ARGS",
                     help="named extra train args, e.g. bc500='--bc-epochs 500' (repeatable)")
    run.add_argument("--only-variant", nargs="+", default=None, metavar="NAME",
                     help="run only these variants of the grid file, e.g. gp100 mix50")
    run.add_argument("--train-args", default=None, help="train args of every cell, one quoted string, e.g. '-n 200000' (replace the grid file's train_args)")
    run.add_argument("--jobs", type=int, default=None, help="local train processes at once (default: one per core); with --ray-address local: the Ray instance's CPUs")
    run.add_argument(
        "--ray-address", default=None, metavar="ADDRESS",
        help="run cells as Ray tasks (extra cluster): host:port of a running cluster's head, as `ray start --head` "
             "prints it (e.g. 127.0.0.2:6379); auto (the cluster this machine joined with ray start); ray://host:port "
             "(Ray Client, port 10001); or local (start a Ray instance here)",
    )
    run.add_argument("--storage-path", default=None, help="with Ray: a folder every node sees, where the cells run")
    run.add_argument("--max-retries", type=int, default=None, metavar="N",
                     help="with Ray: submit a cell whose node or Ray worker was lost again, up to N times (default 2); "
                          "it continues from its last snapshot in --storage-path, else starts over")
    run.add_argument("--max-cells", type=int, default=None, help="run at most that many unfinished cells, then stop")
    run.add_argument("--dry-run", action="store_true", help="print the cells and their commands, run nothing")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")

    report = sub.add_parser("report", help="CSV, markdown tables and learning curves of a benchmark folder")
    report.add_argument("bench", nargs="+", help="benchmark folder(s) (or any folder of run folders); several make one table")
    report.add_argument("-o", "--output", default=None, help="where to write (default: the benchmark folder)")
    report.add_argument("--reps", type=int, default=10_000, help="bootstrap replications")
    report.add_argument("--no-plots", action="store_true", help="tables only")
    report.add_argument("--curve-metric", nargs="+", default=[], metavar="METRIC",
                        help="also plot these env metrics' learning curves, e.g. success formation_loss")
    report.add_argument("--bar-metric", nargs="+", default=[], metavar="METRIC",
                        help="draw these final-evaluation metrics per variant and reward as bars (paper Fig. 7), "
                             "e.g. success formation_loss")
    report.add_argument("--score", default=None, metavar="METRIC",
                        help="what the statistics (mean, IQM, P(EDRD > X)) are over, per run: the team return (default) "
                             "or an env metric of the final evaluation, e.g. success, win_rate, train_maps_success")
    report.add_argument("--rename-variant", nargs="+", default=[], type=variant_rename, metavar="OLD=NEW",
                        help="report the runs of variant OLD as NEW, for one setting two grids named apart, "
                             "e.g. team_park=R0 (=default: no variant)")
    report.add_argument("--env", nargs="+", default=None, metavar="ENV",
                        help="report only these envs' runs (tables and PNGs), e.g. formation-32-0.05")
    report.add_argument("--variant", nargs="+", default=None, metavar="NAME",
                        help="report only these variants' runs (after --rename-variant), e.g. one preset of a grid")

    report.add_argument("--baseline", nargs="+", default=(), metavar="METHOD",
                        help="compare every method with these, one P(X > METHOD) column each, instead of P(EDRD > X), "
                             "e.g. 'team + team' 'team + bc' (a method is 'reward + variant', as the table names it)")

    archive = sub.add_parser("archive", help="copy a benchmark folder's summaries and curves (no models) to commit them")
    archive.add_argument("bench", help="benchmark folder")
    archive.add_argument("dest", help="where to copy (e.g. benchmarks/results/spread_main)")

    tsne = sub.add_parser("tsne", help="t-SNE of policies' (obs, action) pairs vs the demonstrations (Fig. 8)")
    tsne.add_argument("runs", nargs="+", help="run folders (label=folder to name one)")
    tsne.add_argument("-o", "--output", default="tsne.png", help="PNG to write")
    tsne.add_argument("--demos", default=None, help="demonstrations .npz (default: the first run's demos.npz)")
    tsne.add_argument("--n-pairs", type=int, default=1000, help="(obs, action) pairs per run and of the expert")
    tsne.add_argument("--seed", type=int, default=0, help="seed of the episodes, the subsampling and t-SNE")
    tsne.add_argument("--perplexity", type=float, default=30.0, help="t-SNE perplexity")
    return parser


def grid_from_args(args: argparse.Namespace) -> bm.Grid:
    """The grid file (if any) with the command line's lists on top."""
    data: Dict[str, Any] = bm.load_grid(args.grid).to_dict() if args.grid else {}
    for key, value in (("envs", args.env), ("algos", args.algo), ("rewards", args.reward), ("seeds", args.seeds)):
        if value is not None:
            data[key] = value
    if args.variant:
        data["variants"] = [{"name": v.name, "args": list(v.args)} for v in map(bm.parse_variant, args.variant)]
    if args.only_variant:
        data = bm.select_variants(data, args.only_variant, args.grid or "the command line")
    if args.train_args is not None:
        data["train_args"] = shlex.split(args.train_args)
    return bm.grid_from_dict(data, args.grid or "the command line")


def run(args: argparse.Namespace) -> bm.BenchmarkResult:
    grid = grid_from_args(args)
    if args.dry_run:
        cells = grid.cells()
        for cell in cells:
            status = bm.cell_status(args.output, cell) or "pending"
            command = bm.train_command(cell, os.path.join(args.output, cell.name), grid.train_args)
            print(f"{cell.name} [{status}]: python {shlex.join(command[1:])}")
        print(f"{len(cells)} cells.")
        return bm.BenchmarkResult(pending=[c.name for c in cells])
    os.makedirs(args.output, exist_ok=True)
    progress = not args.no_progress
    if args.ray_address:
        max_retries = 2 if args.max_retries is None else args.max_retries
        result = bm.run_ray(args.output, grid, args.ray_address, args.storage_path, args.max_cells, progress, args.jobs,
                            max_retries)
    else:
        for flag, value in (("--storage-path", args.storage_path), ("--max-retries", args.max_retries)):
            if value is not None:
                raise bm.GridError(f"{flag} goes with --ray-address (local cells run in the benchmark folder).")
        result = bm.run_local(args.output, grid, args.jobs, args.max_cells, progress)
    retried = f", {len(result.retried)} retried after a lost node" if result.retried else ""
    print(
        f"{len(result.finished)} cells finished, {len(result.skipped)} already done, {len(result.failed)} failed"
        f"{retried}, {len(result.pending)} left for the next invocation; benchmark folder: {args.output}"
    )
    for name, reasons in result.retried.items():
        outcome = "failed" if name in result.failed else "finished" if name in result.finished else "stopped"
        print(f"  retried: {name}: lost {len(reasons)} time(s), then {outcome}; first loss: {reasons[0]}", file=sys.stderr)
    for name, error in result.failed.items():
        print(f"  failed: {name}: {error.splitlines()[0] if error else ''}", file=sys.stderr)
    if result.interrupted:
        raise SystemExit(EXIT_SIGINT)
    return result


def main(argv: Optional[Sequence[str]] = None) -> Any:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = make_parser().parse_args(argv)
    if args.command == "run":
        return run(args)
    if args.command == "report":
        from edrd_sb3.zoo.report import write_report

        report = write_report(args.bench, args.output, reps=args.reps, plots=not args.no_plots, argv=argv,
                              curve_metrics=args.curve_metric, score=args.score,
                              bar_metrics=args.bar_metric, variant_names=dict(args.rename_variant),
                              envs=args.env, variants=args.variant, baselines=args.baseline)
        print(report["markdown"])
        files = report["files"]
        print(f"Wrote {files['csv']}, {files['markdown']}" + "".join(f", {p}" for p in files["plots"]))
        return report
    if args.command == "archive":
        archived = bm.archive_benchmark(args.bench, args.dest)
        print(f"Archived {len(archived)} finished runs of {args.bench} in {args.dest} "
              f"(report it with: python -m edrd_sb3.benchmark report {args.dest})")
        return archived
    from edrd_sb3.zoo.tsne import tsne_figure

    labelled = [item.partition("=")[::2] if "=" in item else ("", item) for item in args.runs]
    distances = tsne_figure(
        [folder for _, folder in labelled], args.output, labels=[label or None for label, _ in labelled],
        demos=args.demos, n_pairs=args.n_pairs, seed=args.seed, perplexity=args.perplexity,
    )
    for label, distance in distances.items():
        print(f"  {label:30s} energy distance to the demonstrations {distance:.4f}")
    print(f"Wrote {args.output}")
    return distances


def cli() -> None:
    """Entry point: mistakes and missing extras end with one ``error:`` line instead of a traceback."""
    try:
        result = main()
    except (bm.GridError, MissingExtraError, FileNotFoundError, ValueError, KeyError) as err:
        message = err.args[0] if isinstance(err, KeyError) and err.args else err
        print(f"python -m edrd_sb3.benchmark: error: {message}", file=sys.stderr)
        sys.exit(2)
    if isinstance(result, bm.BenchmarkResult) and result.failed:
        sys.exit(1)  # a cell retried after a lost node and then finished is no failure: exit 0, the summary names it


if __name__ == "__main__":
    cli()
