"""
How a run's training statistics moved: means of ``progress.csv`` columns over windows of timesteps, as a markdown
table (the numbers behind ``python -m edrd_sb3.plot --key ...``).

Reads the run's ``progress.csv`` (joined to the runs it continues, as ``plot`` does); a row counts in the window
its ``time/total_timesteps`` falls in, and a column's mean skips the rows that did not log it. Default columns: the
periodic success (formation) or win rate (SMAX), D on expert and agent pairs, share entropy, the least paid living
agent's share and each agent's mean share.

    python benchmarks/progress_table.py bench/formation_collapse/formation-32-0.05-rmappo-edrd-s2 --every 250000
"""

import argparse
import glob
import os
from typing import Dict, List, Sequence

import numpy as np

from edrd_sb3.zoo.curves import PROGRESS_TIMESTEPS, load_progress
from edrd_sb3.zoo.runs import RunPaths

DEFAULT_COLUMNS = ("eval/success", "eval/win_rate", "edrd/d_expert", "edrd/d_agent", "edrd/share_entropy", "edrd/share_min")


def window_means(columns: Dict[str, np.ndarray], keys: Sequence[str], every: float) -> List[Dict[str, float]]:
    """One row per window ``[k * every, (k + 1) * every)`` of timesteps that has a logged row: its end and the
    mean of each key over the rows there that logged it (NaN if none did)."""
    steps = columns[PROGRESS_TIMESTEPS]
    windows = np.floor(steps / every).astype(int)
    rows = []
    for w in np.unique(windows):
        inside = windows == w
        row = {"until": (w + 1) * every}
        for key in keys:
            values = columns[key][inside]
            values = values[np.isfinite(values)]
            row[key] = float(values.mean()) if len(values) else np.nan
        rows.append(row)
    return rows


def one_run_folder(path: str, holding: str = "progress.csv", hint: str = " (runs write progress.csv since 2026-12-21)") -> str:
    """The one run folder at or below ``path`` with a file ``holding`` (finished or still training); of a run
    continued with ``train -i`` (a benchmark cell resumed after an interruption), the latest part."""
    found = sorted(os.path.abspath(os.path.dirname(f)) for f in glob.glob(os.path.join(path, "**", holding), recursive=True))
    earlier = {root for folder in found for root in RunPaths(folder, "").chain()[:-1]}
    found = [folder for folder in found if folder not in earlier]
    if len(found) != 1:
        raise SystemExit(f"Expected one run folder with a {holding} under {path}, found {len(found)}: {found[:5]}; "
                         f"point this at one run folder or benchmark cell{hint}.")
    return found[0]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="a run folder (or a benchmark cell holding one), finished or still training")
    parser.add_argument("--every", type=float, default=250_000, help="window width in timesteps")
    parser.add_argument("--keys", nargs="*", default=None, help="progress.csv columns (default: see above)")
    args = parser.parse_args()
    root = one_run_folder(args.run)
    columns = load_progress(RunPaths(root, ""))
    if args.keys:
        missing = [k for k in args.keys if k not in columns]
        if missing:
            raise SystemExit(f"{root}/progress.csv has no {', '.join(missing)}; it has: {', '.join(sorted(columns))}")
        keys = list(args.keys)
    else:
        shares = sorted((k for k in columns if k.startswith("edrd/share/")), key=lambda k: int(k.rpartition("/")[2]))
        keys = [k for k in DEFAULT_COLUMNS if k in columns] + shares
    print(f"{root}: means of progress.csv columns per {args.every:g} timesteps\n")
    print("| timesteps up to | " + " | ".join(keys) + " |")
    print("|---|" + "---|" * len(keys))
    for row in window_means(columns, keys, args.every):
        print(f"| {row['until'] / 1e6:.2f}M | " + " | ".join(f"{row[k]:.3f}" for k in keys) + " |")


if __name__ == "__main__":
    main()
