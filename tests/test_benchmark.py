"""Benchmark grids (local and Ray), their report, Optuna HPO and the t-SNE analysis, with tiny budgets."""

import csv
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from edrd_sb3 import benchmark, collect_demonstrations, save_demonstrations, train
from edrd_sb3.zoo import benchmark as bm
from edrd_sb3.zoo import ray_executor
from edrd_sb3.zoo import report, tsne
from edrd_sb3.zoo.errors import MissingExtraError, require
from edrd_sb3.zoo.runs import RunPaths

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENV = {**os.environ, "PYTHONPATH": ROOT}
# 2 copies x 3 agents x 32 steps = 192 timesteps per rollout; 2 rollouts, one periodic evaluation each.
TINY = "-n 384 --verbose 0 --eval-freq 192 --eval-episodes 2 --final-eval-episodes 3 --save-freq 192 " \
       "-params n_envs:2 n_steps:32 batch_size:96 n_epochs:1 edrd.n_updates:2 edrd.batch_size:64"


@pytest.fixture(scope="module")
def tiny_demos(tmp_path_factory):
    path = tmp_path_factory.mktemp("demos") / "spread.npz"
    return save_demonstrations(str(path), collect_demonstrations("spread", 50, seed=0, progress=False))


def grid_args(bench, demos, *extra):
    return ["run", "-o", str(bench), "--env", "spread", "--reward", "edrd", "team", "--seeds", "0",
            "--train-args", f"{TINY} --demos {demos}", "--no-progress", *extra]


def train_commands(cell_folder):
    """The train command lines a cell's log records (one per invocation that ran it)."""
    path = os.path.join(cell_folder, bm.TRAIN_LOG)
    return [line for line in open(path, encoding="utf-8") if line.startswith("$ ")] if os.path.isfile(path) else []


@pytest.fixture(scope="module")
def local_bench(tmp_path_factory, tiny_demos):
    """A two-cell grid stopped after the first cell, with the second cell part-way (as if killed), then resumed."""
    bench = tmp_path_factory.mktemp("bench")
    mp = pytest.MonkeyPatch()
    mp.setenv("PYTHONPATH", ROOT)  # the cells' train processes import this checkout
    try:
        first = benchmark.main(grid_args(bench, tiny_demos, "--max-cells", "1", "--jobs", "1"))
        team = bm.Cell("spread", "ppo", "team", bm.Variant(), 0)
        # A killed train of the second cell: a checkpoint at 192 timesteps, no final model, no summary.
        cell_folder = os.path.join(str(bench), team.name)
        command = bm.train_command(team, cell_folder, f"{TINY} --demos {tiny_demos}".split())
        subprocess.run(command, check=True, env=ENV, stdout=subprocess.DEVNULL)
        partial = RunPaths(os.path.join(cell_folder, "ppo", "spread_1"), "spread")
        for path in (partial.final_model, partial.summary, partial.checkpoint(384)):
            os.remove(path)
        second = benchmark.main(grid_args(bench, tiny_demos))
        third = benchmark.main(grid_args(bench, tiny_demos))
    finally:
        mp.undo()
    return {"bench": str(bench), "first": first, "second": second, "third": third, "partial": partial}


@pytest.mark.slow
def test_local_grid_resumes_only_the_missing_cell(local_bench):
    bench, first, second, third = (local_bench[k] for k in ("bench", "first", "second", "third"))
    assert first.finished == ["spread-ppo-edrd-s0"] and first.pending == ["spread-ppo-team-s0"]
    assert second.skipped == ["spread-ppo-edrd-s0"] and second.finished == ["spread-ppo-team-s0"] and not second.failed
    assert third.skipped == ["spread-ppo-edrd-s0", "spread-ppo-team-s0"] and not third.finished
    assert len(train_commands(os.path.join(bench, "spread-ppo-edrd-s0"))) == 1  # never re-run
    # the interrupted cell continued its snapshot with -i, in a new run folder of the same cell
    team_folder = os.path.join(bench, "spread-ppo-team-s0")
    (resumed,) = train_commands(team_folder)
    assert f"-i {local_bench['partial'].root}" in resumed
    summary = yaml.safe_load(open(os.path.join(team_folder, "ppo", "spread_2", "summary.yml")))
    assert summary["interrupted"] is None and summary["num_timesteps"] == 384 and summary["reward"] == "team"
    args = yaml.safe_load(open(os.path.join(team_folder, "ppo", "spread_2", "args.yml")))
    assert args["continues_run"] == os.path.abspath(local_bench["partial"].root)
    state = yaml.safe_load(open(os.path.join(team_folder, bm.CELL_STATE)))
    assert state["status"] == "done" and state["run_folder"].endswith("spread_2")


@pytest.mark.slow
def test_report_rows_and_table(local_bench, tmp_path):
    out = benchmark.main(["report", local_bench["bench"], "-o", str(tmp_path), "--reps", "200"])
    rows = list(csv.DictReader(open(tmp_path / "runs.csv")))
    assert [(r["env"], r["algo"], r["reward"], r["variant"], r["seed"], r["timesteps"]) for r in rows] == [
        ("spread", "ppo", "edrd", "default", "0", "384"), ("spread", "ppo", "team", "default", "0", "384"),
    ]
    assert rows[1]["run_folder"] == os.path.join("spread-ppo-team-s0", "ppo", "spread_2")  # the finished run only
    assert all(np.isfinite(float(r["final_mean_team_return"])) and r["final_mean_collisions"] != "" for r in rows)
    markdown = (tmp_path / "report.md").read_text()
    assert "### spread (ppo, 384 timesteps)" in markdown and "python -m edrd_sb3.benchmark report" in markdown
    assert "| edrd | 1 (0) |" in markdown and "| team | 1 (0) |" in markdown
    assert (tmp_path / "curves_spread_ppo.png").stat().st_size > 0 and out["files"]["plots"]


def fake_run(bench, cell, final, curve):
    """A finished cell without training: the files report reads."""
    paths = RunPaths(os.path.join(bench, cell.name, cell.algo, f"{cell.env}_1"), cell.env)
    os.makedirs(paths.root)
    summary = {"env": cell.env, "algo": cell.algo, "reward": cell.reward, "seed": cell.seed, "num_timesteps": 1000,
               "final_mean_team_return": final, "final_std_team_return": 1.0, "interrupted": None, "wall_time_s": 10.0,
               "final_metrics": {"collisions": {"mean": 0.5, "std": 0.1}}}
    open(paths.summary, "w").write(yaml.safe_dump(summary))
    np.savez(paths.evaluations, timesteps=np.array([500, 1000]), results=np.array([[curve, curve], [final, final]]),
             metric_collisions=np.array([[0.6, 0.6], [0.5, 0.5]]))
    bm.write_state(bench, cell, "done")


def test_a_cell_done_by_a_later_invocation_keeps_no_earlier_error(tmp_path):
    bench, cell = str(tmp_path / "bench"), bm.Cell("spread", "ppo", "edrd", bm.Variant(), 0)
    os.makedirs(os.path.join(bench, cell.name))
    bm.write_state(bench, cell, "interrupted", error="train stopped on a signal")
    bm.write_state(bench, cell, "done", wall_time_s=3.0)
    state = yaml.safe_load(open(os.path.join(bench, cell.name, bm.CELL_STATE)))
    assert state["status"] == "done" and "error" not in state and state["wall_time_s"] == 3.0


def test_report_says_when_final_evaluations_mix_map_protocols(tmp_path):
    bench = str(tmp_path / "bench")
    cells = [bm.Cell("formation-32-0.15", "rmappo", "team", bm.Variant(), seed) for seed in range(2)]
    for cell in cells:
        fake_run(bench, cell, 50.0, 40.0)
    newer = RunPaths(os.path.join(bench, cells[1].name, "rmappo", "formation-32-0.15_1"), "formation-32-0.15")
    summary = yaml.safe_load(open(newer.summary))
    summary["final_eval_maps"] = "each"
    summary["final_metrics"]["train_maps_success"] = {"mean": 0.8, "std": 0.4}
    open(newer.summary, "w").write(yaml.safe_dump(summary))
    markdown = report.write_report(bench, reps=200, plots=False)["markdown"]
    assert "mix protocols (maps drawn at random from the pool: team s0; every map of the pool once: team s1)" in markdown
    assert "| 0.8 ± 0 (1 of 2 runs) |" in markdown


def test_report_statistics_over_an_env_metric(tmp_path):
    """--score success: formation and SMAX claims are about success / win rates, not returns."""
    bench = str(tmp_path / "bench")
    for seed, (edrd, team) in enumerate([(0.2, 0.6), (0.4, 0.5), (0.3, 0.7)]):
        for reward, success in (("edrd", edrd), ("team", team)):
            cell = bm.Cell("formation-32-0.15", "rmappo", reward, bm.Variant(), seed)
            fake_run(bench, cell, 50.0, 40.0)
            paths = RunPaths(os.path.join(bench, cell.name, "rmappo", "formation-32-0.15_1"), "formation-32-0.15")
            summary = yaml.safe_load(open(paths.summary))
            if not (reward == "team" and seed == 2):  # an older run without the metric
                summary["final_metrics"]["success"] = {"mean": success, "std": 0.5}
            open(paths.summary, "w").write(yaml.safe_dump(summary))
    markdown = report.write_report(bench, reps=200, plots=False, score="success")["markdown"]
    assert "Score: success" in markdown and "Without success, left out of the statistics: team s2." in markdown
    rows = {line.split(" | ")[0][2:]: line.split(" | ") for line in markdown.splitlines() if line.startswith(("| edrd | 3", "| team | 2"))}
    assert rows["edrd"][1] == "3 (0,1,2)" and rows["team"][1] == "2 (0,1)"
    for method, mean, low, high in (("edrd", 0.30, 0.20, 0.40), ("team", 0.55, 0.50, 0.60)):
        point, ci = rows[method][2].split(" [")
        lower, upper = (float(x) for x in ci.rstrip("]").split(", "))
        assert float(point) == pytest.approx(mean) and low <= lower <= float(point) <= upper <= high
    assert rows["team"][4] == "0.00 [0.00, 0.00]"
    # the learning-curve column follows the score: these runs have no success curve, so it is left out
    assert "learning-curve mean" not in markdown
    with pytest.raises(ValueError, match="No run has the score 'sucess'; these runs have: collisions, success"):
        report.write_report(bench, reps=200, plots=False, score="sucess")
    # a group where no run has the score: named, with no empty statistics table
    fake_run(bench, bm.Cell("formation-64-0.15", "rmappo", "team", bm.Variant(), 0), 50.0, 40.0)
    markdown = report.write_report(bench, reps=200, plots=False, score="success")["markdown"]
    group = markdown.split("### formation-64-0.15")[1]
    assert "Without success, left out of the statistics: team s0." in group and "| method | seeds |" not in group
    assert markdown.count("| method | seeds |") == 1


def test_report_compares_mechanisms_with_a_chosen_baseline(tmp_path, capsys, monkeypatch):
    """--baseline 'team + team' 'team + bc': a grid without EDRD (demonstration mechanisms) gets P(mechanism > MAPPO +
    team) and P(mechanism > the BC warm start), the two a mechanism must beat."""
    bench = str(tmp_path / "bench")
    for seed, (team, kick, bc) in enumerate([(0.0, 0.8, 0.0), (0.0, 0.9, 0.4), (0.0, 0.0, 0.0)]):
        for variant, success in (("team", team), ("kick", kick), ("bc", bc)):
            cell = bm.Cell("formation-32-0.05", "rmappo", "team", bm.Variant(variant), seed)
            fake_run(bench, cell, 50.0, 40.0)
            paths = RunPaths(os.path.join(bench, cell.name, "rmappo", "formation-32-0.05_1"), "formation-32-0.05")
            summary = yaml.safe_load(open(paths.summary))
            summary["final_metrics"]["success"] = {"mean": success, "std": 0.5}
            open(paths.summary, "w").write(yaml.safe_dump(summary))
    out = benchmark.main(["report", bench, "--score", "success", "--baseline", "team + team", "team + bc", "--no-plots",
                          "--reps", "200"])
    markdown = out["markdown"]
    assert "| P(X > team + team) [95% CI] | P(X > team + bc) [95% CI] |" in markdown and "P(EDRD > X)" not in markdown
    rows = {line.split(" | ")[0][2:]: line.split(" | ") for line in markdown.splitlines() if line.startswith("| team + ") and " | 3 (0,1,2) | " in line}
    # kick beats the baseline's 0 on 2 of 3 seeds and ties on one: 6 of 9 pairs won, 3 tied (counted half)
    assert float(rows["team + kick"][4].split(" [")[0]) == pytest.approx((6 + 3 * 0.5) / 9, abs=0.005)
    assert float(rows["team + bc"][4].split(" [")[0]) == pytest.approx((3 + 6 * 0.5) / 9, abs=0.005)
    assert rows["team + team"][4] == "–"
    # against the BC warm start (0, 0.4, 0): kick's 0.8 and 0.9 win all 6 of their pairs, its 0 ties 2 and loses 1
    assert float(rows["team + kick"][5].split(" [")[0]) == pytest.approx((6 + 2 * 0.5) / 9, abs=0.005)
    assert rows["team + bc"][5] == "–"
    monkeypatch.setattr(sys, "argv", ["benchmark", "report", bench, "--score", "success", "--baseline", "team", "--no-plots"])
    with pytest.raises(SystemExit) as exit_info:
        benchmark.cli()
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "--baseline 'team' is no method of these runs; they have: team + bc, team + kick, team + team" in err


@pytest.mark.slow
def test_report_draws_final_metrics_per_variant_as_bars_like_fig7(tmp_path):
    """--bar-metric success formation_loss: the paper's Fig. 7 (reward presets along x, one bar per reward)."""
    bench = str(tmp_path / "bench")
    for seed in range(2):
        for reward in ("team", "edrd"):
            for preset, success in (("R0", 0.9), ("R1", 0.1)):
                if reward == "edrd" and preset == "R1" and seed == 1:
                    continue  # a cell not run yet
                cell = bm.Cell("formation-32-0.05", "rmappo", reward, bm.Variant(preset), seed)
                fake_run(bench, cell, 50.0, 40.0)
                paths = RunPaths(os.path.join(bench, cell.name, "rmappo", "formation-32-0.05_1"), "formation-32-0.05")
                summary = yaml.safe_load(open(paths.summary))
                summary["final_metrics"]["success"] = {"mean": success - 0.1 * seed, "std": 0.3}
                summary["final_metrics"]["formation_loss"] = {"mean": 3.0 + seed + (reward == "edrd"), "std": 1.0}
                open(paths.summary, "w").write(yaml.safe_dump(summary))
    runs = report.find_runs(bench)
    values = report.variant_metric_values(runs, "success")[("formation-32-0.05", "rmappo")]
    assert list(values) == ["R0", "R1"]
    assert values["R0"] == {"edrd": [0.9, 0.8], "team": [0.9, 0.8]}
    assert values["R1"]["edrd"] == [0.1] and values["R1"]["team"] == pytest.approx([0.1, 0.0])
    loss = report.variant_metric_values(runs, "formation_loss")[("formation-32-0.05", "rmappo")]
    assert loss["R1"] == {"edrd": [4.0], "team": [3.0, 4.0]}
    slots = report.bar_slots({"R0": {"team": [0.9], "edrd": [0.8]}, "R1": {"edrd": [0.1], "team": [0.2]},
                              "team_park": {"team": [0.9]}})
    assert slots[("R0", "team")] == (-0.2, 0.4) and slots[("R0", "edrd")] == (0.2, 0.4)
    assert slots[("R1", "team")] == (0.8, 0.4)  # one left-to-right order of rewards in every variant
    assert slots[("team_park", "team")] == (2.0, 0.4)  # a variant with one reward sits on its tick
    out = benchmark.main(["report", bench, "-o", str(tmp_path / "r"), "--reps", "200", "--score", "success",
                          "--bar-metric", "success", "formation_loss"])
    png = os.path.join(str(tmp_path / "r"), "bars_formation-32-0.05_rmappo.png")
    assert png in out["files"]["plots"] and os.path.getsize(png) > 0
    with pytest.raises(ValueError, match="No run has the score 'formation_los'"):
        report.plot_variant_bars(runs, str(tmp_path), ["success", "formation_los"])
    # another grid ran R0 with the team reward under the name team_park: --rename-variant files it under R0
    park = str(tmp_path / "park")
    for seed in range(3):
        fake_run(park, bm.Cell("formation-32-0.05", "rmappo", "team", bm.Variant("team_park"), seed), 50.0, 40.0)
    with pytest.raises(ValueError, match="is in both.*rename that variant"):  # seeds 0-1 of team R0 are there already
        report.find_runs_in([bench, park], {"team_park": "R0"})
    merged = report.find_runs_in([bench, park], {"team_park": "R2"})
    assert sorted({r.row["variant"] for r in merged}) == ["R0", "R1", "R2"]
    out = benchmark.main(["report", bench, park, "-o", str(tmp_path / "r2"), "--reps", "200", "--no-plots",
                          "--rename-variant", "team_park=R2"])
    assert {r.row["variant"] for r in out["runs"]} == {"R0", "R1", "R2"}
    # a merged folder holds another env too: --env keeps the report (tables and PNGs) to the one asked for
    fake_run(park, bm.Cell("formation-64-0.15", "rmappo", "team", bm.Variant("team_park"), 0), 50.0, 40.0)
    out = benchmark.main(["report", bench, park, "-o", str(tmp_path / "r3"), "--reps", "200", "--rename-variant",
                          "team_park=R2", "--env", "formation-32-0.05"])
    assert {r.row["env"] for r in out["runs"]} == {"formation-32-0.05"} and "formation-64-0.15" not in out["markdown"]
    assert not [p for p in os.listdir(tmp_path / "r3") if "64" in p]
    # a run of another env that both folders hold does not stop a report of this one
    fake_run(bench, bm.Cell("formation-64-0.15", "rmappo", "team", bm.Variant("R2"), 0), 50.0, 40.0)
    with pytest.raises(ValueError, match="is in both"):
        report.find_runs_in([bench, park], {"team_park": "R2"})
    assert {r.row["env"] for r in report.find_runs_in([bench, park], {"team_park": "R2"}, envs=["formation-32-0.05"])} == {
        "formation-32-0.05"}
    with pytest.raises(ValueError, match="No finished run of 'formation-32-0.5'; the runs are of: formation-32-0.05, formation-64"):
        benchmark.main(["report", bench, park, "--no-plots", "--rename-variant", "team_park=R2", "--env", "formation-32-0.5"])
    # --variant keeps one preset of a grid of several (after renaming), here the other grid's runs as R2 and R1
    out = benchmark.main(["report", bench, park, "-o", str(tmp_path / "r4"), "--reps", "200", "--no-plots",
                          "--rename-variant", "team_park=R2", "--env", "formation-32-0.05", "--variant", "R2", "R1"])
    assert {r.row["variant"] for r in out["runs"]} == {"R1", "R2"} and "R0" not in out["markdown"]
    with pytest.raises(ValueError, match="No finished run of variant 'R5'; the runs' variants are: R0, R1, team_park"):
        benchmark.main(["report", bench, park, "--no-plots", "--env", "formation-32-0.05", "--variant", "R5"])
    with pytest.raises(SystemExit):
        benchmark.main(["report", bench, "--rename-variant", "team_park"])


def test_report_of_folders_without_finished_runs_says_so(tmp_path):
    with pytest.raises(FileNotFoundError, match="No finished runs"):
        report.find_runs_in([str(tmp_path), str(tmp_path)])


def test_report_confidence_intervals_do_not_depend_on_numpys_global_seed():
    scores = {"a": np.array([0.2, 0.4, 0.3]).reshape(-1, 1)}
    intervals = []
    for global_seed in (0, 1):
        np.random.seed(global_seed)
        intervals.append(report._interval_estimates(scores, lambda m: np.array([np.mean(m)]), 200)[1]["a"])
    np.testing.assert_array_equal(intervals[0], intervals[1])


@pytest.mark.slow
def test_report_statistics_on_a_fixture(tmp_path):
    bench = str(tmp_path / "bench")
    for seed in range(3):
        fake_run(bench, bm.Cell("spread", "ppo", "edrd", bm.Variant(), seed), -20.0 - seed, -40.0)
        fake_run(bench, bm.Cell("spread", "ppo", "team", bm.Variant(), seed), -40.0 - seed, -45.0)
        fake_run(bench, bm.Cell("spread", "ppo", "edrd", bm.Variant("n10", n_demos=10), seed), -30.0 - seed, -45.0)
    # an interrupted run is no row
    os.makedirs(os.path.join(bench, "x", "ppo", "spread_1"))
    open(os.path.join(bench, "x", "ppo", "spread_1", "summary.yml"), "w").write("interrupted: SIGTERM\nenv: spread\n")
    result = report.write_report(bench, reps=500)
    assert len(result["runs"]) == 9
    stats = report.method_statistics(
        {"edrd": np.array([-20.0, -21.0, -22.0]), "team": np.array([-40.0, -41.0, -42.0])}, {"team": "edrd"}, reps=500
    )
    assert stats["edrd"]["mean"] == pytest.approx(-21.0) and stats["edrd"]["iqm"] == pytest.approx(-21.0)
    assert -22.0 <= stats["edrd"]["mean_ci"][0] <= -21.0 <= stats["edrd"]["mean_ci"][1] <= -20.0
    assert stats["team"]["poi"] == pytest.approx(1.0) and "poi" not in stats["edrd"]
    assert "| team | 3 (0,1,2) | -41.00" in result["markdown"] and "| 1.00 [1.00, 1.00] |" in result["markdown"]
    assert "| edrd + n10 | 3 (0,1,2) | -31.00" in result["markdown"]
    # a variant is compared with EDRD of the same variant where there is one, else with plain EDRD
    assert report.paired_references(["edrd", "team", "edrd + v", "team + v", "team + bc", "uniform + v"]) == {
        "team": "edrd", "edrd + v": "edrd", "team + v": "edrd + v", "team + bc": "edrd", "uniform + v": "edrd + v"}
    assert report.paired_references(["team + v", "edrd + v"]) == {"team + v": "edrd + v"}
    # how fast: the mean of each run's periodic evaluations (curve at 500 steps, final return at 1000)
    team_row = next(line for line in result["markdown"].splitlines() if line.startswith("| team |"))
    assert team_row.endswith("| -43.00 ± 0.41 | 10 s |")
    speed = report.curve_means(report._groups(result["runs"])[("spread", "ppo")])
    np.testing.assert_allclose(speed["edrd"], [-30.0, -30.5, -31.0])
    assert os.path.isfile(os.path.join(bench, "demo_count_spread_ppo.png"))
    out = benchmark.main(["report", bench, "-o", str(tmp_path / "m"), "--reps", "200", "--curve-metric", "collisions"])
    assert os.path.join(str(tmp_path / "m"), "curves_spread_ppo_collisions.png") in out["files"]["plots"]


def test_a_roll_in_run_is_left_out_of_the_learning_curve_mean_not_cutting_the_others_short():
    # a roll-in run's evaluations count the learner's timesteps alone, so its curve ends at a third of the budget
    full, short = np.arange(0, 600_001, 100_000), np.arange(0, 200_001, 100_000)

    def run(variant, t, y, guide=None):
        row = {"reward": "team", "variant": variant, "seed": 0, "timesteps": int(t[-1]), "guide_timesteps": guide}
        return report.Run(row, {"timesteps": t, "results": np.asarray(y, float)})

    methods = {"team + team": [run("team", full, [0, 0, 0, 0.2, 0.4, 0.4, 0.6])],
               "team + rollin": [run("rollin", short, [0, 0, 0], guide=400_000)]}
    assert [r.row["variant"] for r in report.guided_runs([r for rs in methods.values() for r in rs])] == ["rollin"]
    means = report.curve_means(methods)
    assert means["team + team"] == pytest.approx([1.6 / 7]) and len(means["team + rollin"]) == 0


def test_archive_keeps_the_table_and_merges_with_new_seeds(tmp_path, capsys):
    bench, later = str(tmp_path / "bench"), str(tmp_path / "later")
    for seed in range(2):
        fake_run(bench, bm.Cell("spread", "ppo", "edrd", bm.Variant(), seed), -20.0 - seed, -40.0)
    open(os.path.join(bench, bm.GRID_FILE), "w").write("envs: [spread]\nseeds: [0, 1]\n")
    open(os.path.join(bench, "spread-ppo-edrd-s0", "ppo", "spread_1", "spread.zip"), "wb").write(b"model")
    open(os.path.join(bench, "spread-ppo-edrd-s0", "ppo", "spread_1", "progress.csv"), "w").write("time/total_timesteps\n1\n")
    archive = str(tmp_path / "archive")
    benchmark.main(["archive", bench, archive])
    assert "Archived 2 finished runs" in capsys.readouterr().out
    archived_files = sorted(os.path.relpath(os.path.join(d, f), archive) for d, _, fs in os.walk(archive) for f in fs)
    assert os.path.join("spread-ppo-edrd-s0", "ppo", "spread_1", "summary.yml") in archived_files
    assert os.path.join("spread-ppo-edrd-s0", "cell.yml") in archived_files and "grid.yml" in archived_files
    assert not any(name.endswith(".zip") for name in archived_files)  # no models
    # the training statistics (D, shares, PPO's losses) stay plottable: plot --key / plot --table
    assert os.path.join("spread-ppo-edrd-s0", "ppo", "spread_1", "progress.csv") in archived_files
    fake_run(later, bm.Cell("spread", "ppo", "edrd", bm.Variant(), 2), -22.0, -40.0)
    merged = report.write_report([archive, later], str(tmp_path / "out"), reps=200, plots=False)
    assert sorted(r.row["seed"] for r in merged["runs"]) == [0, 1, 2]
    assert "| edrd | 3 (0,1,2) | -21.00" in merged["markdown"]
    assert report.write_report(archive, str(tmp_path / "out1"), reps=200, plots=False)["markdown"].count("| edrd | 2 (0,1)") == 1
    with pytest.raises(ValueError, match="in both"):
        report.write_report([archive, bench], str(tmp_path / "out2"), reps=200, plots=False)
    # archiving the later seed into the same archive: its grid.yml then lists every archived seed
    open(os.path.join(later, bm.GRID_FILE), "w").write("envs: [spread]\nseeds: [2]\n")
    benchmark.main(["archive", later, archive])
    assert yaml.safe_load(open(os.path.join(archive, bm.GRID_FILE)))["seeds"] == [0, 1, 2]
    assert sorted(r.row["seed"] for r in report.write_report(archive, str(tmp_path / "out3"), reps=200, plots=False)["runs"]) == [0, 1, 2]


def test_grid_file_and_errors(tmp_path, capsys, monkeypatch):
    grid = bm.load_grid(os.path.join(ROOT, "benchmarks", "grids", "spread_main.yml"))
    names = [c.name for c in grid.cells()]
    assert len(names) == 20 and "spread-ppo-team-bc500-s4" in names and "spread-ppo-edrd-bc500-s0" not in names
    demo_grid = bm.load_grid(os.path.join(ROOT, "benchmarks", "grids", "spread_demo_count.yml"))
    assert [v.n_demos for v in demo_grid.variants] == [10, 100, 1000, 10000] and len(demo_grid.cells()) == 12
    assert len(bm.load_grid(os.path.join(ROOT, "benchmarks", "grids", "communication_main.yml")).cells()) == 12
    assert bm.parse_variant("bc500=--bc-epochs 500").args == ("--bc-epochs", "500")
    table3 = bm.load_grid(os.path.join(ROOT, "benchmarks", "grids", "formation_table3.yml"))
    methods = {(c.algo, c.reward) for c in table3.cells()}
    assert methods == {("recurrent_ppo", "team"), ("rmappo", "team"), ("rmappo", "edrd")}  # no IPPO + EDRD
    assert len(table3.cells()) == 6 * 3 * 3 and bm.grid_from_dict(table3.to_dict()).cells() == table3.cells()
    with pytest.raises(bm.GridError, match=r"exclude\[0\]"):
        bm.grid_from_dict({"envs": ["spread"], "exclude": [{"algorithm": "ppo"}]})
    bad = tmp_path / "bad.yml"
    bad.write_text("envs: [spread]\nrewards: [edrd, nonsense]\n")
    monkeypatch.setattr(sys, "argv", ["benchmark", "run", str(bad), "-o", str(tmp_path / "b")])
    with pytest.raises(SystemExit) as exit_info:
        benchmark.cli()
    err = capsys.readouterr().err
    assert exit_info.value.code == 2 and err.count("\n") == 1 and "error: Unknown reward mode(s) ['nonsense']" in err
    with pytest.raises(MissingExtraError, match=r"pip install 'edrd_sb3\[hpo\]'"):
        require("optuna_is_not_installed_here", "hpo")


@pytest.mark.slow
def test_ray_grid_returns_results_as_data(tmp_path, tiny_demos, monkeypatch):
    pytest.importorskip("ray", reason="the Ray executor needs the `cluster` extra: pip install -e '.[cluster]'")
    monkeypatch.setenv("PYTHONPATH", ROOT)
    bench = tmp_path / "bench"
    result = benchmark.main(grid_args(bench, tiny_demos, "--ray-address", "local", "--jobs", "2"))
    assert sorted(result.finished) == ["spread-ppo-edrd-s0", "spread-ppo-team-s0"] and not result.failed
    run = bench / "spread-ppo-team-s0" / "ppo" / "spread_1"
    # no shared storage: only the returned data was written here, not the worker's run folder
    assert sorted(os.listdir(run)) == ["evaluations.npz", "summary.yml"]
    assert yaml.safe_load((run / "summary.yml").read_text())["num_timesteps"] == 384
    assert list(np.load(run / "evaluations.npz")["timesteps"]) == [0, 192, 384]  # step 0, then every eval-freq
    rows = report.find_runs(str(bench))
    assert [(r.row["reward"], r.row["timesteps"]) for r in rows] == [("edrd", 384), ("team", 384)]


OPTIMIZE = ["--env", "spread", "-optimize", "--n-startup-trials", "1", "--n-evaluations", "2", "--eval-episodes", "2",
            "-n", "384", "--verbose", "0", "-params", "n_envs:2", "n_steps:32", "batch_size:96", "n_epochs:1"]


@pytest.mark.slow
def test_optuna_study_continued_by_a_second_process(tmp_path, tiny_demos):
    optuna = pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    storage = str(tmp_path / "study.log")
    common = OPTIMIZE + ["--demos", tiny_demos, "-f", str(tmp_path), "--storage", storage, "--study-name", "s"]
    first = train.main(common + ["--n-trials", "3", "--pruner", "none"])  # pruning: the next test
    assert first["n_trials"] == 3
    proc = subprocess.run([sys.executable, "-m", "edrd_sb3.train", *common, "--n-trials", "2", "--pruner", "none"],
                          env=ENV, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Zoo entry for zoo_configs/ppo.yml" in proc.stdout
    study = optuna.load_study(study_name="s", storage=optuna.storages.JournalStorage(
        optuna.storages.journal.JournalFileBackend(storage)))
    assert len(study.trials) == 5 and len({t.number for t in study.trials}) == 5
    # -params keys are fixed, not sampled; the edrd block is searched
    assert "n_steps" not in study.best_trial.params and "edrd.grad_penalty" in study.best_trial.params
    rows = list(csv.DictReader(open(tmp_path / "optimize" / "s" / "trials.csv")))
    assert len(rows) == 5 and all(r["state"] == "COMPLETE" and r["n_evaluations"] == "2" for r in rows)
    best = yaml.safe_load(open(tmp_path / "optimize" / "s" / "best.yml"))
    assert set(best) == {"spread"} and "grad_penalty" in best["spread"]["edrd"]


@pytest.mark.slow
def test_optuna_prunes_on_the_evaluations(tmp_path, tiny_demos, monkeypatch):
    optuna = pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    from edrd_sb3.zoo import optimize

    # every team return is below 1e9: each trial is pruned at its first evaluation
    monkeypatch.setattr(optimize, "make_pruner", lambda *a: optuna.pruners.ThresholdPruner(lower=1e9))
    result = train.main(OPTIMIZE + ["--demos", tiny_demos, "-f", str(tmp_path), "--n-trials", "2"])
    rows = list(csv.DictReader(open(result["trials_csv"])))
    assert [r["state"] for r in rows] == ["PRUNED", "PRUNED"] and all(r["n_evaluations"] == "1" for r in rows)
    assert "best_value" not in result


@pytest.mark.slow
def test_enqueue_default_makes_the_zoo_values_the_first_trial_once(tmp_path, tiny_demos):
    optuna = pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    from edrd_sb3.zoo import hyperparams as hp
    from edrd_sb3.zoo import optimize

    storage = str(tmp_path / "study.log")
    common = OPTIMIZE + ["--demos", tiny_demos, "-f", str(tmp_path), "--storage", storage, "--study-name", "d",
                         "--pruner", "none", "--enqueue-default"]
    train.main(common + ["--n-trials", "1"])
    train.main(common + ["--n-trials", "1"])  # a second process: the default is not tried again
    study = optuna.load_study(study_name="d", storage=optimize.make_storage(storage))
    first, second = study.trials
    zoo = hp.load_hyperparams("ppo", "spread")
    assert first.user_attrs == {"zoo_default": True} and not second.user_attrs
    assert first.params["learning_rate"] == zoo["learning_rate"] and first.params["gamma"] == zoo["gamma"]
    assert first.params["edrd.grad_penalty"] == 10.0 and "n_steps" not in first.params  # -params keys stay fixed
    with pytest.raises(hp.HyperparameterError, match=r"learning_rate='lin_3e-4'.*outside the search space"):
        optimize.default_trial_params({**zoo, "learning_rate": "lin_3e-4"}, "ppo", False, fixed=[])


@pytest.mark.slow
def test_an_interrupted_trial_fails_and_stops_the_study(tmp_path, tiny_demos, monkeypatch):
    pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    from edrd_sb3.zoo import experiment
    from edrd_sb3.zoo.snapshots import StopOnRequestCallback

    class CtrlCInSecondRollout(StopOnRequestCallback):
        def _on_step(self) -> bool:
            if self.num_timesteps >= 192 + 60:  # 6 slots x 32 steps per rollout
                raise KeyboardInterrupt
            return super()._on_step()

    monkeypatch.setattr(experiment, "StopOnRequestCallback", CtrlCInSecondRollout)
    storage = str(tmp_path / "study.log")
    result = train.main(OPTIMIZE + ["--demos", tiny_demos, "-f", str(tmp_path), "--n-trials", "3", "--pruner", "none",
                                    "--storage", storage, "--study-name", "s"])
    assert result["interrupted"] == "KeyboardInterrupt" and "best_value" not in result
    # the partial run's evaluation is not recorded as the trial's value, and no further trial started
    rows = list(csv.DictReader(open(result["trials_csv"])))
    assert [(r["state"], r["value"]) for r in rows] == [("FAIL", "")]
    assert os.path.exists(RunPaths(_only_run(tmp_path / "optimize" / "s" / "trial_0"), "spread").interrupted_model)


@pytest.mark.slow
def test_a_trial_whose_process_died_is_failed_by_the_next_process(tmp_path, tiny_demos, capsys):
    # a SIGKILLed trial sends no more heartbeats: with an RDB storage the next process marks it FAIL
    optuna = pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    import time

    from edrd_sb3.zoo import optimize

    url = f"sqlite:///{tmp_path / 'study.db'}"
    storage = optimize.make_storage(url, grace_period=1)
    with pytest.warns(UserWarning, match="Heartbeat"):  # Optuna: heartbeats are for Study.optimize, not ask()
        dead = optuna.create_study(study_name="k", storage=storage, direction="maximize").ask()
    storage.record_heartbeat(dead._trial_id)  # what the killed process did last
    time.sleep(2.5)
    train.main(OPTIMIZE + ["--demos", tiny_demos, "-f", str(tmp_path), "--n-trials", "1", "--pruner", "none",
                           "--storage", url, "--study-name", "k", "--heartbeat-grace", "1"])
    states = [t.state for t in optuna.load_study(study_name="k", storage=url).trials]
    assert states == [optuna.trial.TrialState.FAIL, optuna.trial.TrialState.COMPLETE]
    assert "Trial 0 of k sent no heartbeat for more than 1 s" in capsys.readouterr().out


def _only_run(folder) -> str:
    (algo,) = os.listdir(folder)
    (run,) = os.listdir(os.path.join(folder, algo))
    return os.path.join(folder, algo, run)


@pytest.mark.slow
def test_tsne_draws_each_run_and_measures_its_distance_to_the_demonstrations(local_bench, tmp_path):
    pytest.importorskip("sklearn", reason="t-SNE needs the `analysis` extra: pip install -e '.[analysis]'")
    from PIL import Image

    runs = [os.path.join(local_bench["bench"], "spread-ppo-edrd-s0", "ppo", "spread_1"),
            os.path.join(local_bench["bench"], "spread-ppo-team-s0", "ppo", "spread_2")]
    out = tmp_path / "tsne.png"
    distances = benchmark.main(["tsne", f"edrd={runs[0]}", f"team={runs[1]}", "-o", str(out), "--n-pairs", "90"])
    assert set(distances) == {"edrd", "team"}
    # 384 steps of training are far from the scripted expert: every run is measurably away from its pairs
    assert all(np.isfinite(d) and d > 0.05 for d in distances.values())
    with Image.open(out) as image:
        assert image.size == (720, 600)  # 6 x 5 inches at 120 dpi
    again = benchmark.main(["tsne", f"edrd={runs[0]}", f"team={runs[1]}", "-o", str(tmp_path / "b.png"), "--n-pairs", "90"])
    assert again == distances  # same seed: same episodes, same subsample


def test_energy_distance_is_zero_between_equal_samples_and_grows_with_a_shift():
    x = np.random.default_rng(0).normal(size=(200, 2))
    assert tsne.energy_distance(x, x) == pytest.approx(0.0)
    assert tsne.energy_distance(np.zeros((1, 2)), np.array([[3.0, 4.0]])) == pytest.approx(10.0)  # 2|x - y|
    shifts = [tsne.energy_distance(x, x + [d, 0.0]) for d in (0.5, 1.0, 2.0)]
    assert 0 < shifts[0] < shifts[1] < shifts[2]


def test_pair_features_put_each_agents_observation_beside_its_one_hot_action():
    obs = np.arange(12, dtype=np.float64).reshape(2, 3, 2)  # 2 steps, 3 agents, 2 features
    actions = np.array([[0, 2, 1], [1, 1, 0]])
    features = tsne.pair_features(obs, actions, n_actions=3)
    assert features.shape == (6, 5)
    np.testing.assert_array_equal(features[1], [2.0, 3.0, 0.0, 0.0, 1.0])  # step 0, agent 1: action 2
    np.testing.assert_array_equal(features[:, 2:].sum(axis=1), np.ones(6))


def test_grid_yml_of_a_folder_run_by_several_invocations_lists_every_seed_and_reward(tmp_path):
    base = {"envs": ["spread"], "rewards": ["edrd", "team"], "train_args": ["-n", "1000"]}
    bm.save_grid(str(tmp_path), bm.grid_from_dict({**base, "seeds": [1, 2]}))
    bm.save_grid(str(tmp_path), bm.grid_from_dict({**base, "seeds": [2, 0]}))
    saved = bm.load_grid(str(tmp_path / "grid.yml"))
    assert saved.seeds == [1, 2, 0] and len(saved.cells()) == 6
    bm.save_grid(str(tmp_path), bm.grid_from_dict({**base, "rewards": ["uniform"], "seeds": [5]}))  # --reward uniform --seeds 5
    saved = bm.load_grid(str(tmp_path / "grid.yml"))
    assert saved.rewards == ["edrd", "team", "uniform"] and saved.seeds == [1, 2, 0, 5]
    bm.save_grid(str(tmp_path), bm.grid_from_dict({**base, "train_args": ["-n", "50"], "seeds": [7]}))  # another grid
    assert bm.load_grid(str(tmp_path / "grid.yml")).seeds == [7]


def test_only_variant_runs_the_named_variants_and_grid_yml_keeps_them_all(tmp_path, capsys):
    grid_file = os.path.join(ROOT, "benchmarks", "grids", "formation_uncertain_d.yml")
    bench = str(tmp_path / "bench")
    benchmark.main(["run", grid_file, "-o", bench, "--seeds", "1", "--only-variant", "gp100", "mix50", "--dry-run"])
    out = capsys.readouterr().out
    assert out.count("[pending]") == 2 and "-edrd-gp100-s1 [pending]" in out and "edrd.uniform_mix:0.5" in out
    with pytest.raises(bm.GridError, match=r"No variant\(s\) \['gp1000'\].*'gp100'"):
        benchmark.main(["run", grid_file, "-o", bench, "--only-variant", "gp1000", "--dry-run"])
    full = bm.load_grid(grid_file).to_dict()
    for names in (["mix50"], ["gp100", "mix50"], ["smooth25"]):  # three invocations
        bm.save_grid(bench, bm.grid_from_dict(bm.select_variants(full, names, grid_file)))
    saved = bm.load_grid(os.path.join(bench, "grid.yml"))
    assert [v.name for v in saved.variants] == ["mix50", "gp100", "smooth25"]
    changed = bm.select_variants(full, ["mix50"], grid_file)
    changed["variants"][0] = {"name": "mix50", "args": ["-params", "edrd.uniform_mix:0.25"]}  # same name, other settings
    bm.save_grid(bench, bm.grid_from_dict(changed))
    assert bm.load_grid(os.path.join(bench, "grid.yml")).variants[0].args == ("-params", "edrd.uniform_mix:0.25")
    assert len(bm.load_grid(os.path.join(bench, "grid.yml")).variants) == 1


def test_a_cell_waiting_for_a_job_slot_is_queued_not_running(tmp_path, monkeypatch):
    from edrd_sb3.zoo import benchmark as bm

    grid = bm.grid_from_dict({"envs": ["spread"], "algos": ["ppo"], "rewards": ["team"], "seeds": [0, 1]})
    seen = {}

    def fake_execute(cell, cell_folder, train_args, env=None):
        seen[cell.name] = {c.name: bm.cell_status(str(tmp_path), c) for c in grid.cells()}
        raise RuntimeError("not training in this test")

    from edrd_sb3.zoo import executors

    monkeypatch.setattr(executors, "execute_cell", fake_execute)
    bm.run_local(str(tmp_path), grid, jobs=1, progress=False)
    first, second = [c.name for c in grid.cells()]
    assert seen[first] == {first: "running", second: "queued"}
    assert seen[second][second] == "running"


def test_report_prints_env_metrics_and_the_grids_published_numbers(tmp_path):
    bench = str(tmp_path / "bench")
    grid = bm.grid_from_dict({
        "envs": ["spread"], "rewards": ["edrd"],
        "reference": {"source": "paper Table 3", "values": {"spread": {"MAPPO": {"collisions": 0.25, "success": 0.9}}}},
    })
    bm.save_grid(bench, grid)
    for seed in range(2):
        fake_run(bench, bm.Cell("spread", "ppo", "edrd", bm.Variant(), seed), -20.0, -40.0)
    markdown = report.write_report(bench, reps=200, plots=False)["markdown"]
    assert "| method | collisions | success |" in markdown
    assert "| edrd | 0.5 ± 0 | – |" in markdown
    assert "| MAPPO (paper Table 3) | 0.25 | 0.9 |" in markdown
    with pytest.raises(bm.GridError, match="reference"):
        bm.grid_from_dict({"envs": ["spread"], "reference": {"values": {"spread": {"MAPPO": {"success": "90%"}}}}})


@pytest.mark.parametrize("name, cells", [("formation_table3", 54), ("formation_large", 36), ("formation_fig7", 24), ("formation_fig7_32", 24), ("spread_mappo", 20), ("recurrent_mappo", 24), ("recurrent_spread_tuned", 12), ("spread_optuna_best", 18), ("spread_mappo_optuna", 10), ("formation_uncertain_d", 16), ("formation_budget", 6), ("smax_uncertain_d", 9), ("formation_fresh_maps", 6), ("formation_park", 6), ("formation_goal_reward", 6), ("formation_feature_std", 6), ("smax_dead_pairs", 9), ("smax_main", 27), ("smax_5m_vs_6m", 9)])
def test_shipped_grids_load_with_zoo_entries_and_the_papers_numbers(name, cells):
    from edrd_sb3.envs.registry import get_env_spec
    from edrd_sb3.zoo import hyperparams as hp

    grid = bm.load_grid(os.path.join(ROOT, "benchmarks", "grids", f"{name}.yml"))
    assert len(grid.cells()) == cells
    for env in grid.envs:
        get_env_spec(env)
        for algo in grid.algos:  # every env has a zoo entry (n_steps 1.5 x size, Table 1 demos)
            hyperparams = hp.load_hyperparams(algo, env)
            if env.startswith("formation"):
                assert hyperparams["n_steps"] == int(1.5 * int(env.split("-")[1]))
    if grid.reference:
        assert set(grid.reference["values"]) <= set(grid.envs)


def test_every_algorithm_has_an_optuna_search_space():
    pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    from edrd_sb3.sb3.policies import ALGORITHMS
    from edrd_sb3.zoo import optimize

    assert set(ALGORITHMS) <= set(optimize.SAMPLERS)


@pytest.fixture
def start_runner_until_training():
    """Start ``benchmark run`` in its own session; return once its first cell's train has made its run folder.
    Whatever a failing test leaves running (the runner and its trains) is killed at teardown."""
    import signal
    import time

    started = []

    def start(command, train_log, timeout=180):
        # as from a terminal: a shell's background job (`.ci/run &`) would hand it SIGINT ignored, and then
        # Python raises no KeyboardInterrupt (nor can Ray cancel its tasks)
        runner = subprocess.Popen(command, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                  start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        started.append(runner)
        deadline = time.time() + timeout
        while not (train_log.is_file() and "Run folder" in train_log.read_text()):
            assert runner.poll() is None, runner.communicate()[0]
            assert time.time() < deadline, f"no run folder after {timeout} s"
            time.sleep(0.2)
        time.sleep(1.0)
        return runner

    yield start
    for runner in started:
        try:
            os.killpg(runner.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass  # the group ended with the test, as it should
        runner.communicate()


@pytest.mark.slow
@pytest.mark.parametrize("how", ["ctrl-c", "sigterm"])
def test_an_interrupted_grid_starts_no_new_cell_and_marks_the_running_one_interrupted(
    tmp_path, tiny_demos, how, start_runner_until_training
):
    # "ctrl-c": SIGINT to the whole process group, as a terminal sends it; "sigterm": to the runner only,
    # which forwards the stop request to its train process.
    import signal

    bench = tmp_path / "bench"
    long_tiny = TINY.replace("-n 384", "-n 200000").replace("--eval-freq 192", "--eval-freq 0")
    command = [sys.executable, "-m", "edrd_sb3.benchmark", "run", "-o", str(bench), "--env", "spread", "--reward",
               "edrd", "team", "--seeds", "0", "--train-args", f"{long_tiny} --demos {tiny_demos}", "--no-progress",
               "--jobs", "1"]
    runner = start_runner_until_training(command, bench / "spread-ppo-edrd-s0" / bm.TRAIN_LOG)
    if how == "ctrl-c":
        os.killpg(runner.pid, signal.SIGINT)
    else:
        runner.send_signal(signal.SIGTERM)
    out, _ = runner.communicate(timeout=120)
    assert runner.returncode == 130, out
    assert "Interrupted" in out and "0 cells finished" in out and "2 left for the next invocation" in out
    first = yaml.safe_load(open(bench / "spread-ppo-edrd-s0" / bm.CELL_STATE))
    second = yaml.safe_load(open(bench / "spread-ppo-team-s0" / bm.CELL_STATE))
    assert first["status"] == "interrupted" and second["status"] == "queued"
    assert not (bench / "spread-ppo-team-s0" / bm.TRAIN_LOG).exists()  # never started
    assert os.path.isfile(RunPaths(str(bench / "spread-ppo-edrd-s0" / "ppo" / "spread_1"), "spread").interrupted_model)


@pytest.mark.slow
def test_an_interrupted_ray_grid_cancels_its_tasks_and_their_trains_save(tmp_path, tiny_demos, start_runner_until_training):
    # SIGTERM to the runner: the running Ray task is cancelled, its train saves a snapshot in the shared
    # storage and stops; the queued task never starts; both cells are interrupted, the same command continues.
    pytest.importorskip("ray", reason="the Ray executor needs the `cluster` extra: pip install -e '.[cluster]'")
    import signal

    bench, storage = tmp_path / "bench", tmp_path / "storage"
    long_tiny = TINY.replace("-n 384", "-n 200000").replace("--eval-freq 192", "--eval-freq 0")
    command = [sys.executable, "-m", "edrd_sb3.benchmark", "run", "-o", str(bench), "--env", "spread", "--reward",
               "edrd", "team", "--seeds", "0", "--train-args", f"{long_tiny} --demos {tiny_demos}", "--no-progress",
               "--ray-address", "local", "--jobs", "1", "--storage-path", str(storage)]
    runner = start_runner_until_training(command, storage / "spread-ppo-edrd-s0" / bm.TRAIN_LOG)
    runner.send_signal(signal.SIGTERM)
    out, _ = runner.communicate(timeout=180)
    assert runner.returncode == 130, out
    assert "Interrupted" in out and "0 cells finished" in out and "2 left for the next invocation" in out
    for cell in ("spread-ppo-edrd-s0", "spread-ppo-team-s0"):
        assert yaml.safe_load(open(bench / cell / bm.CELL_STATE))["status"] == "interrupted"
    assert not (storage / "spread-ppo-team-s0").exists()  # never started
    assert os.path.isfile(RunPaths(str(storage / "spread-ppo-edrd-s0" / "ppo" / "spread_1"), "spread").interrupted_model)
    assert not [line for line in os.popen("ps -eo args").read().splitlines() if str(storage) in line]  # no train left


def test_the_search_space_holds_the_settings_of_the_mechanisms_a_run_switches_on():
    pytest.importorskip("optuna", reason="HPO needs the `hpo` extra: pip install -e '.[hpo]'")
    import optuna

    from edrd_sb3.zoo import hyperparams as hp
    from edrd_sb3.zoo import optimize

    def sampled(*overrides, fixed=()):
        params = hp.load_hyperparams("rmappo", "formation-32-0.15", overrides=hp.parse_overrides(list(overrides)))
        trial = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0)).ask()
        return optimize.sample_params(trial, "rmappo", False, list(fixed), params)

    assert not any(k.startswith(("demo_loss.", "roll_in.")) or k == "edrd.shaping_coef" for k in sampled())
    both = sampled("demo_loss.coef:1.0", "roll_in.enabled:True")
    assert {"demo_loss.coef", "demo_loss.decay", "demo_loss.until", "roll_in.target", "roll_in.until"} <= set(both)
    assert 0.05 <= both["demo_loss.coef"] <= 5.0 and "roll_in.enabled" not in both  # a search never switches one off
    shaped = sampled("edrd.mode:'potential'", fixed=["edrd.shaping_coef"])
    assert "edrd.shaping_coef" not in shaped  # fixed with -params: not searched
    assert 0.1 <= sampled("edrd.mode:'potential'")["edrd.shaping_coef"] <= 10.0
    additive = sampled("edrd.mode:'uniform'", "edrd.bonus_coef:0.1")
    assert {"edrd.bonus_coef", "edrd.bonus_decay", "edrd.bonus_until"} <= set(additive)
    assert 0.01 <= additive["edrd.bonus_coef"] <= 1.0  # never 0: the search keeps the bonus on


def test_ray_only_flags_and_retries_are_checked_before_anything_runs(tmp_path, monkeypatch, capsys):
    for extra, message in ((["--max-retries", "1"], "--max-retries goes with --ray-address"),
                           (["--storage-path", str(tmp_path)], "--storage-path goes with --ray-address"),
                           (["--ray-address", "local", "--max-retries", "-1"], "--max-retries -1: give 0")):
        monkeypatch.setattr(sys, "argv", ["benchmark", "run", "-o", str(tmp_path / "b"), "--env", "spread", *extra])
        with pytest.raises(SystemExit) as exit_info:
            benchmark.cli()
        err = capsys.readouterr().err
        assert exit_info.value.code == 2 and err.count("\n") == 1 and message in err, err


def test_a_lost_ray_workers_temporary_cell_folder_is_reaped_by_the_next_cell(tmp_path):
    # A Ray worker killed with its node cannot remove its TemporaryDirectory; the next cell on the machine does.
    import socket

    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    host = socket.gethostname()
    folders = {name: tmp_path / f"{bm.CELL_TMP_PREFIX}{host}-{pid}-abc" for name, pid in
               (("dead", dead.pid), ("alive", os.getpid()))}
    folders["other machine"] = tmp_path / f"{bm.CELL_TMP_PREFIX}not-{host}-{dead.pid}-abc"
    for folder in folders.values():
        (folder / "cell").mkdir(parents=True)
    assert bm.reap_cell_folders(str(tmp_path)) == [str(folders["dead"])]
    assert sorted(os.listdir(tmp_path)) == sorted(f.name for k, f in folders.items() if k != "dead")


class _FakeRay:
    """Enough of Ray for the retry loop: each submission of a cell pops its next outcome (an exception or a result)."""

    class exceptions:  # noqa: N801 - as ray.exceptions
        class NodeDiedError(Exception):
            pass

    def __init__(self, outcomes):
        self.outcomes, self.submitted = outcomes, []

    def remote(self, *args, **options):
        """``ray.remote(**options)(body)`` is the fake itself; the task's ``.remote(cell, ...)`` submits."""
        return (lambda body: self) if not args else _submit(self, *args)

    def wait(self, running, num_returns):
        return running[:1], running[1:]

    def get(self, ref):
        outcome = self.submitted[ref][1]
        if isinstance(outcome, BaseException):
            raise outcome
        return outcome


def _submit(fake, cell, train_args, storage):
    fake.submitted.append((cell.name, fake.outcomes[cell.name].pop(0)))
    return len(fake.submitted) - 1  # the ref: an index into submitted


@pytest.mark.parametrize("max_retries", [0, 1, 2])
def test_a_lost_ray_cell_is_submitted_again_up_to_max_retries(tmp_path, max_retries):
    grid = bm.Grid(envs=["spread"], rewards=["edrd", "team"])
    edrd, team = grid.cells()
    done = {"run": "ppo/spread_1", "summary": {"final_mean_team_return": -20.0, "interrupted": None}, "evaluations": {}}
    lost = _FakeRay.exceptions.NodeDiedError("Task failed because the node it was running on is dead. Node IP: 127.0.0.3")
    fake = _FakeRay({edrd.name: [lost, lost, done], team.name: [done]})
    result = bm.BenchmarkResult()
    with open(os.devnull, "w") as terminal:
        ray_executor._run_ray_tasks(fake, str(tmp_path), grid, "local", None, [edrd, team], [edrd, team], result, False,
                          max_retries, terminal)
    state = yaml.safe_load(open(tmp_path / edrd.name / bm.CELL_STATE))
    if max_retries == 2:
        assert result.finished == [team.name, edrd.name] and not result.failed
        assert result.retried == {edrd.name: [str(lost)] * 2} and state["status"] == "done" and state["retries"] == 2
    else:
        assert result.finished == [team.name] and list(result.failed) == [edrd.name]
        assert f"lost its Ray node or worker {max_retries + 1} time(s) (--max-retries {max_retries})" in result.failed[edrd.name]
        assert result.retried == ({edrd.name: [str(lost)] * 2} if max_retries else {}) and state["status"] == "failed"
    assert [name for name, _ in fake.submitted].count(edrd.name) == max_retries + 1
