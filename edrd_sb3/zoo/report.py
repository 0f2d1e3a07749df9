"""Benchmark report: one CSV row per run, a markdown table and learning curves per env (statistics by ``rliable``).

Rows come from every ``summary.yml`` of a finished run (``interrupted: null``) under the benchmark folder;
the variant and its declared ``n_demos`` from the cell's ``cell.yml`` when there is one. Statistics are
over seeds, on one score per run: the final evaluation's mean true team return, or one of its env metrics
(``score="success"``, ``"win_rate"``): the mean and the interquartile
mean (IQM) with 95% stratified-bootstrap confidence intervals, and the probability of improvement
P(EDRD > X) (Mann-Whitney; P(X > baseline) for chosen baseline methods instead), all from ``rliable.library`` / ``rliable.metrics``. Beside them, how fast a
method learns: the mean of each run's periodic evaluations over the evaluation times all runs of the table
share (the area under its learning curve divided by the budget), mean ± std over seeds.
"""

import csv
import dataclasses
import os
import shlex
import time
import warnings
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from edrd_sb3.zoo.bench_folder import CELL_STATE, GRID_FILE, load_curve, read_yaml
from edrd_sb3.zoo.curves import pyplot
from edrd_sb3.zoo.errors import require
from edrd_sb3.zoo.runs import RunPaths, finished_run_folders, run_log_folder

REFERENCE_REWARD = "edrd"
BASE_COLUMNS = (
    "env", "algo", "reward", "variant", "n_demos", "seed", "timesteps", "final_mean_team_return",
    "final_std_team_return", "wall_time_s", "timesteps_per_s", "commit", "run_folder",
)


@dataclasses.dataclass
class Run:
    """One finished run: its CSV row and learning curve."""

    row: Dict[str, Any]
    curve: Dict[str, np.ndarray]

    @property
    def method(self) -> str:
        return method_label(self.row["reward"], self.row["variant"])


def method_label(reward: str, variant: str) -> str:
    """``team`` or ``team + bc500``: what a table row and a curve are labelled with."""
    return reward if variant in ("", "default", None) else f"{reward} + {variant}"


def _run_order(run: Run) -> Tuple[str, str, str, int]:
    """Rows and curves by env, algo, method, then seed."""
    return str(run.row["env"]), str(run.row["algo"]), run.method, int(run.row["seed"] or 0)


def find_runs(bench: str) -> List[Run]:
    """Every finished run under ``bench`` (a benchmark folder or any folder of run folders), sorted."""
    runs = []
    for folder in finished_run_folders(bench):
        summary = read_yaml(os.path.join(folder, "summary.yml"))
        if summary.get("final_mean_team_return") is None:
            continue
        cell = read_yaml(os.path.join(run_log_folder(RunPaths(folder, "")), CELL_STATE))
        row: Dict[str, Any] = {
            "env": summary.get("env"),
            "algo": summary.get("algo"),
            "reward": summary.get("reward"),
            "variant": cell.get("variant", "default"),
            "n_demos": cell.get("n_demos"),
            "seed": summary.get("seed", cell.get("seed")),
            "timesteps": summary.get("num_timesteps"),
            "final_mean_team_return": summary.get("final_mean_team_return"),
            "final_std_team_return": summary.get("final_std_team_return"),
            "wall_time_s": summary.get("wall_time_s"),
            "timesteps_per_s": summary.get("timesteps_per_s"),
            "commit": summary.get("commit"),
            "run_folder": os.path.relpath(folder, bench),
            "final_eval_maps": summary.get("final_eval_maps"),
            "guide_timesteps": summary.get("guide_timesteps"),
        }
        for name, stats in sorted((summary.get("final_metrics") or {}).items()):
            row[f"final_mean_{name}"] = stats.get("mean")
            row[f"final_std_{name}"] = stats.get("std")
        runs.append(Run(row, load_curve(RunPaths(folder, str(row["env"])).evaluations)))
    runs.sort(key=_run_order)
    return runs


def find_runs_in(
    benches: Sequence[str],
    variant_names: Optional[Mapping[str, str]] = None,
    envs: Optional[Sequence[str]] = None,
    variants: Optional[Sequence[str]] = None,
) -> List[Run]:
    """
    The finished runs of several benchmark folders (e.g. an archive in the repo and this week's new seeds)
    as one list; ``run_folder`` then names the folder too.

    :param variant_names: old -> new variant name, for runs of one setting that two grids named apart
        (e.g. ``team_park`` of one grid is ``R0`` of the Fig. 7 grid)
    :param envs: only the runs of these envs (:func:`runs_of_envs`); the others are not compared either
    :param variants: only the runs of these variants (after renaming), e.g. one preset of a grid of several
    :raises ValueError: when two folders hold the same run (env, algo, method, seed), or a variant has no run
    :raises FileNotFoundError: when none of the folders holds a finished run
    """
    found = [(bench, run) for bench in benches for run in find_runs(bench)]
    if not found:
        raise FileNotFoundError(f"No finished runs (summary.yml with interrupted: null) under {', '.join(map(repr, benches))}.")
    if envs:  # before the duplicate check: other envs' runs are not compared
        wanted = {id(run) for run in runs_of_envs([run for _, run in found], envs)}
        found = [(bench, run) for bench, run in found if id(run) in wanted]
    for _, run in found:
        run.row["variant"] = (variant_names or {}).get(run.row["variant"], run.row["variant"])
    if variants:
        missing = sorted(set(variants) - {run.row["variant"] for _, run in found})
        if missing:
            have = ", ".join(sorted({str(run.row["variant"]) for _, run in found}))
            raise ValueError(f"No finished run of variant {', '.join(map(repr, missing))}; the runs' variants are: {have}.")
        found = [(bench, run) for bench, run in found if run.row["variant"] in variants]
    runs: List[Run] = []
    seen: Dict[Tuple[Any, ...], str] = {}
    for bench, run in found:
        if len(benches) > 1:
            run.row["run_folder"] = os.path.join(bench, run.row["run_folder"])
        key = (run.row["env"], run.row["algo"], run.method, run.row["seed"])
        if key in seen:
            renamed = " (or rename that variant to a name the other folder does not use)" if variant_names else ""
            raise ValueError(
                f"{key} is in both {seen[key]!r} and {run.row['run_folder']!r}: give each run to one folder only{renamed}."
            )
        seen[key] = run.row["run_folder"]
        runs.append(run)
    runs.sort(key=_run_order)
    return runs


def runs_of_envs(runs: Sequence[Run], envs: Sequence[str]) -> List[Run]:
    """
    The runs of ``envs`` only (a merged report about one setting).

    :raises ValueError: naming the envs the runs have, when one of ``envs`` has no run
    """
    found = sorted({str(run.row["env"]) for run in runs})
    missing = [env for env in envs if env not in found]
    if missing:
        raise ValueError(f"No finished run of {', '.join(map(repr, missing))}; the runs are of: {', '.join(found)}.")
    return [run for run in runs if run.row["env"] in envs]


def write_csv(path: str, runs: Sequence[Run]) -> str:
    """One row per run; metric columns are the union over runs (blank where a run has none)."""
    from edrd_sb3.core.atomic import atomic_path

    columns = list(BASE_COLUMNS) + sorted({k for r in runs for k in r.row} - set(BASE_COLUMNS))
    with atomic_path(path, suffix=".csv") as tmp:
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=columns, restval="")
            writer.writeheader()
            for run in runs:
                writer.writerow(run.row)
    return path


def _groups(runs: Sequence[Run]) -> Dict[Tuple[str, str], Dict[str, List[Run]]]:
    """(env, algo) -> method -> runs, in order of appearance."""
    groups: Dict[Tuple[str, str], Dict[str, List[Run]]] = {}
    for run in runs:
        groups.setdefault((run.row["env"], run.row["algo"]), {}).setdefault(run.method, []).append(run)
    return groups


def reference_method(methods: Sequence[str]) -> Optional[str]:
    """EDRD without a variant if present, else the first EDRD variant, else ``None``."""
    if REFERENCE_REWARD in methods:
        return REFERENCE_REWARD
    return next((m for m in methods if m.split(" + ")[0] == REFERENCE_REWARD), None)


def paired_references(methods: Sequence[str]) -> Dict[str, str]:
    """
    Method -> the EDRD method it is compared with: EDRD with the same variant where the table has it
    (``team + optuna16`` vs ``edrd + optuna16``), else :func:`reference_method` (``team + bc500`` vs ``edrd``).
    The reference itself has no entry.
    """
    default = reference_method(methods)
    pairs = {}
    for method in methods:
        variant = method.split(" + ", 1)[1] if " + " in method else ""
        same = method_label(REFERENCE_REWARD, variant)
        reference = same if same in methods and same != method else default
        if reference is not None and reference != method:
            pairs[method] = reference
    return pairs


def baseline_pairs(methods: Sequence[str], baseline: str) -> Dict[str, str]:
    """Method -> ``baseline`` for every other method (``report --baseline``); ``{}`` when the table lacks it."""
    return {m: baseline for m in methods if m != baseline} if baseline in methods else {}


def require_baseline(runs: Sequence[Run], baselines: Sequence[str]) -> None:
    """
    :raises ValueError: when a baseline names no method of ``runs`` (a typo, a variant not renamed), naming theirs
    """
    methods = sorted({r.method for r in runs})
    for baseline in baselines:
        if baseline not in methods:
            raise ValueError(f"--baseline {baseline!r} is no method of these runs; they have: {', '.join(methods)}.")


def _interval_estimates(scores: Dict[str, Any], func: Any, reps: int, seed: int = 0) -> Tuple[Dict[str, Any], Dict[str, Any]]:
    """``rliable.library.get_interval_estimates`` (stratified bootstrap, 95% percentile CIs), seeded."""
    library = require("rliable.library", "benchmark")
    # the bootstrap also draws from numpy's global generator (measured: the CIs changed with np.random.seed
    # although random_state was passed), so it is seeded here and restored after, for reports that reproduce
    global_state = np.random.get_state()
    np.random.seed(seed)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FutureWarning)  # arch: random_state is deprecated (rliable passes it)
            return library.get_interval_estimates(scores, func, reps=reps, random_state=np.random.RandomState(seed))
    finally:
        np.random.set_state(global_state)


def _mean_and_error(values: np.ndarray, reps: int) -> Tuple[np.ndarray, List[List[float]]]:
    """The mean of one value per seed as ``[mean]`` and its 95% bootstrap CI as matplotlib's ``yerr``."""
    point, ci = _interval_estimates({"x": np.asarray(values, dtype=np.float64)[:, None]}, lambda s: np.array([np.mean(s)]), reps)
    return point["x"], [[point["x"][0] - ci["x"][0, 0]], [ci["x"][1, 0] - point["x"][0]]]


def method_statistics(
    scores: Dict[str, np.ndarray], references: Mapping[str, str], reps: int = 10_000, seed: int = 0,
    improvement: bool = False,
) -> Dict[str, Dict[str, Any]]:
    """
    Mean and IQM with 95% bootstrap CIs per method, and P(reference > method) with its CI.

    :param scores: method -> final returns over seeds, shape [n_seeds]
    :param references: method -> the method it is compared with (:func:`paired_references`)
    :param reps: bootstrap replications
    :param improvement: P(method > reference) instead, a mechanism against its baseline (:func:`baseline_pairs`)
    """
    metrics = require("rliable.metrics", "benchmark")
    matrices = {m: np.asarray(v, dtype=np.float64).reshape(-1, 1) for m, v in scores.items()}

    def aggregate(x: np.ndarray) -> np.ndarray:
        return np.array([metrics.aggregate_mean(x), metrics.aggregate_iqm(x)])

    points, intervals = _interval_estimates(matrices, aggregate, reps, seed)
    stats = {
        m: {"n": len(matrices[m]), "mean": points[m][0], "mean_ci": intervals[m][:, 0], "iqm": points[m][1],
            "iqm_ci": intervals[m][:, 1]}
        for m in matrices
    }
    for m, poi in improvement_probabilities(scores, references, reps, seed, improvement).items():
        stats[m].update(poi)
    return stats


def improvement_probabilities(
    scores: Dict[str, np.ndarray], references: Mapping[str, str], reps: int = 10_000, seed: int = 0,
    improvement: bool = False,
) -> Dict[str, Dict[str, Any]]:
    """Method -> ``poi``, P(reference > method), and its 95% CI ``poi_ci`` (rliable; P(method > reference) with
    ``improvement``), for the methods of ``references`` that have scores, as :func:`method_statistics` reports them."""
    metrics = require("rliable.metrics", "benchmark")
    matrices = {m: np.asarray(v, dtype=np.float64).reshape(-1, 1) for m, v in scores.items()}
    pairs = {m: [matrices[m], matrices[r]] if improvement else [matrices[r], matrices[m]]
             for m, r in references.items() if m in matrices and r in matrices}
    if not pairs:
        return {}
    poi, poi_ci = _interval_estimates(pairs, metrics.probability_of_improvement, reps, seed)
    return {m: {"poi": float(np.squeeze(poi[m])), "poi_ci": np.squeeze(poi_ci[m])} for m in pairs}


def guided_runs(runs: Sequence[Run]) -> List[Run]:
    """The runs a roll-in guide played part of: their periodic evaluations sit at the learner's timesteps, not at
    the env steps (learner + guide) the budget counts, so their curves end early and are not on the others' axis."""
    return [r for r in runs if r.row.get("guide_timesteps")]


def curve_means(methods: Mapping[str, Sequence[Run]], key: str = "results") -> Dict[str, np.ndarray]:
    """
    Method -> each run's mean of ``key`` over the periodic evaluations at the times every run of ``methods``
    has (the learning curve's area divided by its length; higher = learnt sooner), leaving out the
    :func:`guided_runs` (a method with only those gets an empty array); ``{}`` when a run has no curve (the table
    then leaves the column out).
    """
    runs = [r for rs in methods.values() for r in rs]
    if any(not r.curve or key not in r.curve or not len(r.curve.get("timesteps", [])) for r in runs):
        return {}
    guided = {id(r) for r in guided_runs(runs)}
    kept = {method: [r for r in rs if id(r) not in guided] for method, rs in methods.items()}
    timesteps, matrix = _curve_matrix([r for rs in kept.values() for r in rs], key)  # one row per kept run
    if not len(timesteps):
        return {}
    means, start = {}, 0
    for method, rs in kept.items():
        means[method] = matrix[start : start + len(rs)].mean(axis=1)
        start += len(rs)
    return means


TEAM_RETURN = "team_return"


def score_keys(score: Optional[str] = None) -> Tuple[str, str]:
    """The CSV row key and the learning-curve key of a report's score: the team return (``None`` or
    ``"team_return"``) or an env metric of the final evaluation (``"success"``)."""
    if score in (None, TEAM_RETURN):
        return "final_mean_team_return", "results"
    return f"final_mean_{score}", f"metric_{score}"


def require_score(runs: Sequence[Run], score: Optional[str]) -> None:
    """
    :raises ValueError: when no run has ``score`` (a typo, or a metric of another env), naming the scores they have
    """
    key = score_keys(score)[0]
    if any(r.row.get(key) is not None for r in runs):
        return
    known = sorted({k[len("final_mean_"):] for r in runs for k in r.row if k.startswith("final_mean_") and r.row[k] is not None})
    raise ValueError(f"No run has the score {score!r}; these runs have: {', '.join(known)}.")


def _ci(point: float, ci: np.ndarray) -> str:
    return f"{point:.2f} [{ci[0]:.2f}, {ci[1]:.2f}]"


def markdown_tables(
    runs: Sequence[Run], command: str, commit: Optional[str], reps: int = 10_000,
    reference_values: Optional[Mapping[str, Any]] = None, score: Optional[str] = None,
    baselines: Sequence[str] = (),
) -> str:
    """
    Markdown to paste into docs/results.md: a heading with the command and commit, a table per env.

    :param score: what the statistics are over, per run: the team return (default) or an env metric such as
        ``success``; a run without it is left out of the statistics, and the table says which
    :param baselines: the methods (e.g. ``team + team``, ``team + bc``) every other one is compared with, one
        P(X > baseline) column each, instead of P(EDRD > X)
    """
    require_score(runs, score)
    require_baseline(runs, baselines)
    score_key, curve_key = score_keys(score)
    what = ("Return: the final model's mean true team return over the final evaluation's episodes" if score in
            (None, TEAM_RETURN) else f"Score: {score}, the final evaluation's mean of that env metric")
    run_commits = sorted({str(r.row["commit"]) for r in runs if r.row.get("commit")})
    lines = [
        f"Generated by `{command}` at commit {commit or 'unknown'} on {time.strftime('%Y-%m-%d', time.gmtime())}; "
        f"runs trained at {', '.join(run_commits) or 'unknown commits'}.",
        f"{what}, one value per seed; mean and IQM over seeds with 95% stratified-bootstrap CIs, "
        + (f"P(X > B) each method's probability of improvement (rliable) over the baseline B ({', '.join(baselines)})."
           if baselines else
           "P(EDRD > X) the probability of improvement (rliable), against EDRD with X's own variant where the table has it."),
        "",
    ]
    for (env, algo), all_methods in _groups(runs).items():
        steps = sorted({int(r.row["timesteps"]) for rs in all_methods.values() for r in rs})
        lines += [f"### {env} ({algo}, {'/'.join(str(s) for s in steps)} timesteps)", ""]
        scored = {m: [r for r in rs if r.row.get(score_key) is not None] for m, rs in all_methods.items()}
        methods = {m: rs for m, rs in scored.items() if rs}
        missing = [f"{m} s{r.row['seed']}" for m, rs in all_methods.items() for r in rs if r.row.get(score_key) is None]
        if missing:
            lines += [f"Without {score}, left out of the statistics: {', '.join(missing)}.", ""]
        if methods:  # a group where no run has the score keeps its "left out" line and metric table
            lines += _statistics_table(methods, score_key, curve_key, reps, baselines)
        lines += protocol_note(all_methods)
        lines += metric_table(all_methods, (reference_values or {}).get("values", {}).get(env), (reference_values or {}).get("source"))
    return "\n".join(lines)


def _statistics_table(methods: Mapping[str, Sequence[Run]], score_key: str, curve_key: str, reps: int,
                      baselines: Sequence[str] = ()) -> List[str]:
    """The mean / IQM / P(EDRD > X) (or one P(X > baseline) per baseline) table of one (env, algo) group, one row
    per method."""
    scores = {m: np.array([r.row[score_key] for r in rs]) for m, rs in methods.items()}
    if baselines:  # a column per baseline: a mechanism counts only if it beats each (MAPPO + team and BC, say)
        comparisons = [(b, baseline_pairs(list(methods), b), True) for b in baselines]
    else:
        reference = reference_method(list(methods))
        comparisons = [(reference, paired_references(list(methods)), False)]
    stats = method_statistics(scores, comparisons[0][1], reps=reps, improvement=comparisons[0][2])
    columns = [stats] + [improvement_probabilities(scores, refs, reps, improvement=better) for _, refs, better in comparisons[1:]]
    versus = " | ".join(f"P(X > {ref}) [95% CI]" if better else f"P({ref} > X) [95% CI]" if ref else "P(EDRD > X)"
                        for ref, _, better in comparisons)
    speed = curve_means(methods, curve_key)
    lines = [f"| method | seeds | mean [95% CI] | IQM [95% CI] | {versus} |{' learning-curve mean |' if speed else ''} wall per run |",
             "|---|---|---|---|" + "---|" * len(comparisons) + ("---|" if speed else "") + "---|"]
    for method, rs in methods.items():
        s = stats[method]
        pois = []
        for (ref, refs, _), column in zip(comparisons, columns):
            c = column.get(method, {})
            poi = _ci(c["poi"], c["poi_ci"]) if "poi" in c else "–"
            if "poi" in c and refs[method] != ref:
                poi += f" vs {refs[method]}"
            pois.append(poi)
        poi = " | ".join(pois)
        wall = np.mean([float(r.row["wall_time_s"] or np.nan) for r in rs])
        seeds = ",".join(str(r.row["seed"]) for r in rs)
        curve = ""
        if speed:
            curve = f" {speed[method].mean():.2f} ± {speed[method].std():.2f} |" if len(speed[method]) else " – |"
        lines.append(f"| {method} | {s['n']} ({seeds}) | {_ci(s['mean'], s['mean_ci'])} | "
                     f"{_ci(s['iqm'], s['iqm_ci'])} | {poi} |{curve} {wall:.0f} s |")
    runs = [r for rs in methods.values() for r in rs]
    guided = guided_runs(runs) if speed else []
    if guided:
        cut = ", ".join(f"{r.method} s{r.row['seed']} (learner {r.row['timesteps']:,} + guide {r.row['guide_timesteps']:,})" for r in guided)
        lines += ["", "Left out of the learning-curve mean, their evaluations counting the learner's timesteps alone: "
                  f"{cut}."]
    return lines + [""]


PROTOCOLS = {"each": "every map of the pool once", "drawn": "maps drawn at random from the pool"}


def protocol_note(methods: Mapping[str, Sequence["Run"]]) -> List[str]:
    """A line saying which final evaluations played every map once and which drew maps, when a table mixes them
    (map-pool envs; runs trained before the protocol was recorded count as drawn)."""
    runs = [r for rs in methods.values() for r in rs]
    if not any(r.row.get("final_eval_maps") for r in runs):
        return []
    by_protocol: Dict[str, List[str]] = {}
    for method, rs in methods.items():
        for r in rs:
            by_protocol.setdefault(r.row.get("final_eval_maps") or "drawn", []).append(f"{method} s{r.row['seed']}")
    if len(by_protocol) == 1:
        return [f"Final evaluations: {PROTOCOLS.get(next(iter(by_protocol)), next(iter(by_protocol)))}.", ""]
    parts = "; ".join(f"{PROTOCOLS.get(name, name)}: {', '.join(cells)}" for name, cells in sorted(by_protocol.items()))
    return [f"Final evaluations mix protocols ({parts}): compare their rows with care.", ""]


def metric_table(
    methods: Mapping[str, Sequence["Run"]], reference: Optional[Mapping[str, Mapping[str, float]]], source: Optional[str]
) -> List[str]:
    """
    A markdown table of the env's metrics (final evaluation means, then mean ± std over seeds) per
    method, with the grid's published ``reference`` rows beneath (e.g. the paper's Table 3).
    """
    names = sorted({k[len("final_mean_"):] for rs in methods.values() for r in rs for k in r.row
                    if k.startswith("final_mean_") and k != "final_mean_team_return" and r.row[k] is not None})
    names = [n for n in names if n != "ep_length"] + (["ep_length"] if any("final_mean_ep_length" in r.row for rs in methods.values() for r in rs) else [])
    ref_names = sorted({m for metrics in (reference or {}).values() for m in metrics})
    columns = list(dict.fromkeys(names + ref_names))
    if not columns:
        return []
    lines = ["| method | " + " | ".join(columns) + " |", "|---" * (len(columns) + 1) + "|"]
    for method, rs in methods.items():
        cells = []
        for name in columns:
            values = np.array([r.row.get(f"final_mean_{name}") for r in rs if r.row.get(f"final_mean_{name}") is not None], float)
            partial = f" ({len(values)} of {len(rs)} runs)" if 0 < len(values) < len(rs) else ""
            cells.append(f"{values.mean():.3g} ± {values.std():.2g}{partial}" if len(values) else "–")
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    for method, metrics in (reference or {}).items():
        lines.append(f"| {method} ({source}) | " + " | ".join(f"{metrics[n]:.3g}" if n in metrics else "–" for n in columns) + " |")
    return lines + [""]


def _curve_matrix(runs: Sequence[Run], key: str = "results") -> Tuple[np.ndarray, np.ndarray]:
    """Timesteps shared by the runs' evaluations and the per-run means of ``key`` there, [n_runs, n_t]."""
    curves = [r.curve for r in runs if r.curve and len(r.curve.get("timesteps", [])) > 0 and key in r.curve]
    if not curves:
        return np.zeros(0), np.zeros((0, 0))
    common = curves[0]["timesteps"]
    for c in curves[1:]:
        common = np.intersect1d(common, c["timesteps"])
    rows = []
    for c in curves:
        index = {int(t): i for i, t in enumerate(c["timesteps"])}
        rows.append([float(np.mean(c[key][index[int(t)]])) for t in common])
    return np.asarray(common), np.asarray(rows)


def plot_learning_curves(runs: Sequence[Run], out_dir: str, reps: int = 2_000, metric: Optional[str] = None) -> List[str]:
    """``curves_<env>_<algo>.png``: mean ± 95% bootstrap CI over seeds of the periodic evaluations, the
    final evaluation marked at the end (mean ± CI over seeds). With ``metric`` (an env metric such as
    ``success``) that metric instead of the team return, in ``curves_<env>_<algo>_<metric>.png``.
    Returns the files written."""
    plt = pyplot()
    final_key, key = score_keys(metric)
    written = []
    for (env, algo), methods in _groups(runs).items():
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for i, (method, rs) in enumerate(methods.items()):
            colour = f"C{i}"
            timesteps, matrix = _curve_matrix(rs, key)
            if len(timesteps):
                point, ci = _interval_estimates({method: matrix[:, None, :]}, lambda x: np.mean(x, axis=0)[0], reps)
                ax.plot(timesteps, point[method], color=colour, label=f"{method} (n={len(matrix)})")
                ax.fill_between(timesteps, ci[method][0], ci[method][1], color=colour, alpha=0.2)
            final = np.array([r.row.get(final_key) for r in rs if r.row.get(final_key) is not None], dtype=np.float64)
            if not len(final):
                continue
            x = float(np.mean([r.row["timesteps"] for r in rs]))
            ax.errorbar([x], *_mean_and_error(final, reps),
                        fmt="*", color=colour, markersize=10, capsize=3,
                        label=None if len(timesteps) else f"{method} (n={len(final)})")
        ax.set_xlabel("timesteps")
        ax.set_ylabel("true team return" if metric is None else metric)
        ax.set_title(f"{env} ({algo}): mean ± 95% CI over seeds; * final evaluation")
        ax.legend(fontsize=8)
        written.append(_save_figure(plt, fig, os.path.join(out_dir, f"curves_{env}_{algo}{'' if metric is None else '_' + metric}.png")))
    return written


def plot_demo_count(runs: Sequence[Run], out_dir: str, reps: int = 2_000, score: Optional[str] = None) -> List[str]:
    """``demo_count_<env>_<algo>.png`` (paper Fig. 9): the final score (default: return) vs the variants'
    declared ``n_demos``."""
    written = []
    key = score_keys(score)[0]
    for (env, algo), methods in _groups([r for r in runs if r.row.get("n_demos") is not None and r.row.get(key) is not None]).items():
        plt = pyplot()
        by_reward: Dict[str, Dict[int, List[float]]] = {}
        for rs in methods.values():
            for r in rs:
                by_reward.setdefault(r.row["reward"], {}).setdefault(int(r.row["n_demos"]), []).append(r.row[key])
        fig, ax = plt.subplots(figsize=(6, 4))
        for reward, points in by_reward.items():
            counts = sorted(points)
            point, ci = _interval_estimates(
                {str(n): np.asarray(points[n], dtype=np.float64)[:, None] for n in counts}, lambda s: np.array([np.mean(s)]), reps
            )
            mean = np.array([point[str(n)][0] for n in counts])
            low = np.array([ci[str(n)][0, 0] for n in counts])
            high = np.array([ci[str(n)][1, 0] for n in counts])
            ax.errorbar(counts, mean, yerr=[mean - low, high - mean], marker="o", capsize=3, label=reward)
        ax.set_xscale("log")
        ax.set_xlabel("number of demonstrations (n_demos)")
        ax.set_ylabel("final true team return" if score in (None, TEAM_RETURN) else f"final {score}")
        ax.set_title(f"{env} ({algo}): mean ± 95% CI over seeds")
        ax.legend()
        written.append(_save_figure(plt, fig, os.path.join(out_dir, f"demo_count_{env}_{algo}.png")))
    return written


def variant_metric_values(runs: Sequence[Run], metric: str) -> Dict[Tuple[str, str], Dict[str, Dict[str, List[float]]]]:
    """(env, algo) -> variant -> reward -> the runs' final-evaluation means of ``metric`` (seeds in order);
    runs without the metric are left out."""
    key = score_keys(metric)[0]
    values: Dict[Tuple[str, str], Dict[str, Dict[str, List[float]]]] = {}
    for run in runs:
        if run.row.get(key) is None:
            continue
        group = values.setdefault((run.row["env"], run.row["algo"]), {})
        group.setdefault(str(run.row["variant"]), {}).setdefault(str(run.row["reward"]), []).append(float(run.row[key]))
    return values


def reward_order(variants: Dict[str, Dict[str, List[float]]]) -> List[str]:
    """The rewards of ``variants`` in first-seen order: one left-to-right order and colour per reward."""
    return list(dict.fromkeys(r for by_reward in variants.values() for r in by_reward))


def bar_slots(variants: Dict[str, Dict[str, List[float]]]) -> Dict[Tuple[str, str], Tuple[float, float]]:
    """(x, width) of each (variant, reward) bar: the i-th variant's bars side by side around x = i, one
    width for all (0.8 / the most rewards any variant has), so a variant run with one reward only sits on
    its tick instead of in a gap beside it. Rewards keep one left-to-right order in every variant."""
    rewards = reward_order(variants)
    width = 0.8 / max([len(by_reward) for by_reward in variants.values()] + [1])
    slots = {}
    for i, (variant, by_reward) in enumerate(variants.items()):
        present = [r for r in rewards if r in by_reward]
        for j, reward in enumerate(present):
            slots[(variant, reward)] = (i + (j - (len(present) - 1) / 2) * width, width)
    return slots


def plot_variant_bars(runs: Sequence[Run], out_dir: str, metrics: Sequence[str], reps: int = 2_000) -> List[str]:
    """``bars_<env>_<algo>.png`` (paper Fig. 7): one panel per env metric of the final evaluation (e.g.
    ``success``, ``formation_loss``), the variants along x and one bar per reward: mean over seeds with a
    95% bootstrap CI, each seed a dot. Returns the files written.

    :raises ValueError: when no run has one of ``metrics`` (:func:`require_score`)
    """
    for metric in metrics:
        require_score(runs, metric)
    per_metric = {m: variant_metric_values(runs, m) for m in metrics}
    written = []
    for env, algo in dict.fromkeys(g for values in per_metric.values() for g in values):
        plt = pyplot()
        fig, axes = plt.subplots(1, len(metrics), figsize=(4.5 * len(metrics), 4), squeeze=False)
        for ax, metric in zip(axes[0], metrics):
            variants = per_metric[metric].get((env, algo), {})
            rewards = reward_order(variants)
            slots, labelled = bar_slots(variants), set()
            for (variant, reward), (x, width) in slots.items():
                j = rewards.index(reward)
                seeds = np.asarray(variants[variant][reward], dtype=np.float64)
                mean, error = _mean_and_error(seeds, reps)
                ax.bar(x, mean[0], width, color=f"C{j}", alpha=0.6, label=None if reward in labelled else reward)
                labelled.add(reward)
                ax.errorbar([x], mean, yerr=error, color="k", capsize=3)
                ax.plot(np.full(len(seeds), x), seeds, "o", color=f"C{j}", markersize=4, markeredgecolor="k")
            ax.set_xticks(range(len(variants)))
            ax.set_xticklabels(list(variants), rotation=20)
            ax.set_ylabel(f"final {metric}")
            ax.legend(fontsize=8)
        fig.suptitle(f"{env} ({algo}): mean ± 95% CI over seeds, dots: seeds")
        written.append(_save_figure(plt, fig, os.path.join(out_dir, f"bars_{env}_{algo}.png")))
    return written


def _save_figure(plt: Any, fig: Any, path: str) -> str:
    """Lay out, write and close ``fig``; return ``path``."""
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def write_report(bench: Union[str, Sequence[str]], out_dir: Optional[str] = None, reps: int = 10_000, plots: bool = True,
                 argv: Sequence[str] = (), curve_metrics: Sequence[str] = (), score: Optional[str] = None,
                 bar_metrics: Sequence[str] = (), variant_names: Optional[Mapping[str, str]] = None,
                 envs: Optional[Sequence[str]] = None, variants: Optional[Sequence[str]] = None,
                 baselines: Sequence[str] = ()) -> Dict[str, Any]:
    """
    Write ``runs.csv``, ``report.md`` and the PNGs into ``out_dir`` (default: the first benchmark folder).

    :param bench: a benchmark folder, or several whose runs make one table (the first one's
        ``grid.yml`` gives the reference values)
    :param curve_metrics: env metrics (e.g. ``success``) to plot learning curves of, besides the return
    :param score: the per-run number the statistics are over (:func:`markdown_tables`); default the team return
    :param bar_metrics: env metrics to draw per variant and reward as bars (:func:`plot_variant_bars`, Fig. 7)
    :param variant_names: old -> new variant name (:func:`find_runs_in`)
    :param envs: report only the runs of these envs (tables and PNGs); default every env found
    :param variants: report only the runs of these variants (after ``variant_names``); default every variant
    :param baselines: compare every method with each of these, P(X > baseline) (:func:`markdown_tables`)
    :return: the files written and the runs found
    """
    from edrd_sb3.core.atomic import atomic_write_text
    from edrd_sb3.zoo.experiment import git_commit

    benches = [bench] if isinstance(bench, str) else list(bench)
    runs = find_runs_in(benches, variant_names, envs, variants)
    out_dir = out_dir or benches[0]
    os.makedirs(out_dir, exist_ok=True)
    command = shlex.join(["python", "-m", "edrd_sb3.benchmark", *argv]) if argv else (
        shlex.join(["python", "-m", "edrd_sb3.benchmark", "report", *benches]))
    grid = next((g for g in (read_yaml(os.path.join(b, GRID_FILE)) for b in benches) if g), {})
    markdown = markdown_tables(runs, command, git_commit(), reps=reps, reference_values=grid.get("reference"),
                               score=score, baselines=baselines)
    files = {"csv": write_csv(os.path.join(out_dir, "runs.csv"), runs), "markdown": os.path.join(out_dir, "report.md")}
    atomic_write_text(files["markdown"], markdown + "\n")
    files["plots"] = (
        plot_learning_curves(runs, out_dir)
        + [p for m in curve_metrics for p in plot_learning_curves(runs, out_dir, metric=m)]
        + plot_demo_count(runs, out_dir, score=score)
        + (plot_variant_bars(runs, out_dir, bar_metrics) if bar_metrics else [])
    ) if plots else []
    return {"files": files, "runs": runs, "markdown": markdown}
