"""The measurement scripts of ``benchmarks/`` still run (tiny budgets): their numbers are in docs/results.md."""

import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENV = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": ROOT}
TINY = ["--n-envs", "2", "--n-steps", "16", "--chunks", "1", "--rollouts-per-chunk", "1", "--n-demos", "50"]


def run_script(name, *args, cwd=ROOT):
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", name), *args], env=ENV, cwd=cwd,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


@pytest.mark.parametrize("args, arms", [
    (["--stock-mpe2"], "adapter/stock-mpe2"),
    (["--stock-padding", "--env", "communication", "--n-demos", "50"], "PadSpaces/stock-padding"),
    (["--algo", "rmappo", "--chunk-length", "4", "--env", "formation-32-0.15", "--n-demos", "16"], "chunks-4/episodes"),
])
def test_throughput_prints_the_ratio_of_its_two_arms(args, arms):
    out = run_script("throughput.py", *TINY, *args)
    ratio = float(re.search(rf"ratio {re.escape(arms)} = ([0-9.]+)", out).group(1))
    assert ratio > 0 and "command: python" in out


def test_value_errors_prints_one_row_per_part_of_training(tmp_path):
    out = run_script("value_errors.py", "--algo", "ppo", "--env", "spread", "-n", "1536", "-f", str(tmp_path),
                     "--verbose", "0", "--final-eval-episodes", "0", "--eval-freq", "0",
                     "-params", "n_envs:2", "n_steps:32", "batch_size:96", "n_epochs:1", "n_demos:50")
    rows = [line for line in out.splitlines() if re.match(r"\| [0-9]+/[0-9]+ \|", line)]
    assert len(rows) == 8  # 8 rollouts of 192 steps, fewer than 10 parts
