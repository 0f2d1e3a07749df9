"""``python -m edrd_sb3.train`` end to end with tiny budgets: files, interruption, resumption, algos."""

import io
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch as th
import yaml

from edrd_sb3 import EDRDCallback, collect_demonstrations, save_demonstrations, train
from edrd_sb3.sb3.policies import saved_timesteps
from edrd_sb3.zoo import experiment
from edrd_sb3.zoo.snapshots import StopOnRequestCallback, resume_point
from edrd_sb3.zoo.runs import RunPaths
from edrd_sb3.zoo import curves

# 2 copies x 3 agents = 6 slots, 32 steps per rollout: 192 timesteps per rollout.
TINY = ["-params", "n_envs:2", "n_steps:32", "edrd.n_updates:2", "edrd.batch_size:64"]
TINY_PPO = ["-params", "batch_size:96", "n_epochs:1"]
ROLLOUT = 2 * 3 * 32


@pytest.fixture(scope="module")
def tiny_demos(tmp_path_factory):
    """50 expert steps on spread, so no test collects the zoo's 1000."""
    path = tmp_path_factory.mktemp("demos") / "spread.npz"
    return save_demonstrations(str(path), collect_demonstrations("spread", 50, seed=0, progress=False))


def run(tmp_path, demos, *extra, algo="ppo", n=4 * ROLLOUT):
    argv = ["--algo", algo, "--env", "spread", "-n", str(n), "-f", str(tmp_path), "--demos", demos, "--verbose", "0"]
    tiny = TINY + (TINY_PPO if algo != "a2c" else [])
    return train.main(argv + ["--eval-freq", "0", "--final-eval-episodes", "0", *tiny, *extra])


def test_smoke_run_writes_every_file(tmp_path, tiny_demos):
    summary = run(
        tmp_path, tiny_demos, "--eval-freq", str(2 * ROLLOUT), "--eval-episodes", "2", "--save-freq", str(2 * ROLLOUT),
        "--final-eval-episodes", "2", "--bc-epochs", "1",
    )
    paths = RunPaths(summary["run_folder"], "spread")
    assert summary["run_folder"] == os.path.join(str(tmp_path), "ppo", "spread_1")
    for name in ("final_model", "best_model", "best_vecnormalize", "discriminator", "vecnormalize", "demonstrations",
                 "config", "args", "command", "monitor", "evaluations", "progress"):
        assert os.path.isfile(getattr(paths, name)), name
    assert [saved_timesteps(p) for p in paths.checkpoints()] == [2 * ROLLOUT, 4 * ROLLOUT]
    assert os.path.isfile(paths.checkpoint_discriminator(2 * ROLLOUT))
    assert os.path.isfile(paths.checkpoint_vecnormalize(2 * ROLLOUT))
    assert summary["num_timesteps"] == 4 * ROLLOUT and summary["interrupted"] is None
    # 50 steps are two spread episodes: neither is held out (it would halve the cloning), so no accuracy is measured
    assert summary["bc_val_accuracy"] is None and np.isfinite(summary["final_mean_team_return"])
    config = yaml.safe_load(open(paths.config))
    assert config["n_envs"] == 2 and config["edrd"]["n_updates"] == 2 and config["n_demos"] == 1000
    assert "edrd_sb3.train" in open(paths.command).read()
    assert np.load(paths.evaluations)["timesteps"].tolist() == [0, 2 * ROLLOUT, 4 * ROLLOUT]  # step 0: before training
    assert not [f for f in os.listdir(paths.root) if f.startswith(".tmp-")]  # atomic writes left nothing behind
    # SB3's logger rows stay with the run at --verbose 0: one per rollout, the discriminator's metrics in them
    # (and the periodic evaluations' rows, which TeamEvalCallback dumps)
    d_expert = curves.load_progress_curve(paths, 1, "ppo", "edrd/d_expert")
    assert d_expert.timesteps.tolist() == [ROLLOUT, 2 * ROLLOUT, 3 * ROLLOUT, 4 * ROLLOUT]
    assert np.all((d_expert.team_return > 0) & (d_expert.team_return < 1))
    progress = curves.read_progress(paths.progress)
    assert np.isfinite(progress["train/entropy_loss"]).sum() == 3  # every update; the last one after the last row
    assert progress["eval/mean_team_return"][0] == pytest.approx(np.load(paths.evaluations)["results"][0].mean())
    # evaluate's default episodes are the final evaluation's (never the demonstrations' episodes 0, 1, ...)
    from edrd_sb3 import evaluate

    again = evaluate.main(["--algo", "ppo", "--env", "spread", "-f", str(tmp_path), "-n", "2"], out=io.StringIO())
    assert again["team_return"].mean() == pytest.approx(summary["final_mean_team_return"])
    # -i picks the most advanced model of a folder; a checkpoint goes with its own discriminator.
    assert resume_point(paths.root).snapshot.model == paths.final_model
    point = resume_point(paths.checkpoints()[0])
    assert point.num_timesteps == 2 * ROLLOUT and point.snapshot.discriminator == paths.checkpoint_discriminator(2 * ROLLOUT)


class _RaiseAt(StopOnRequestCallback):
    """Raises KeyboardInterrupt in the middle of the third rollout, like a Ctrl-C would."""

    def _on_step(self) -> bool:
        if self.num_timesteps >= 2 * ROLLOUT + 60:
            raise KeyboardInterrupt
        return super()._on_step()


def test_interrupt_then_resume_reaches_the_same_budget_with_the_saved_discriminator(tmp_path, tiny_demos, monkeypatch):
    with monkeypatch.context() as patch:
        patch.setattr(experiment, "StopOnRequestCallback", _RaiseAt)
        first = run(tmp_path, tiny_demos)
    paths = RunPaths(first["run_folder"], "spread")
    assert first["interrupted"] == "KeyboardInterrupt" and first["model"] == paths.interrupted_model
    # The unfinished rollout is dropped, so the saved count is a rollout boundary.
    assert saved_timesteps(paths.interrupted_model) == 2 * ROLLOUT
    saved = th.load(paths.discriminator, weights_only=True)["networks"]

    seen = {}
    original_init = EDRDCallback._init_callback

    def record(self):
        original_init(self)
        seen["networks"] = {k: v.clone() for k, v in self.reward_model.discriminators.networks.state_dict().items()}
        seen["obs_count"] = self.model.get_vec_normalize_env().obs_rms.count

    monkeypatch.setattr(EDRDCallback, "_init_callback", record)
    second = train.main(["-i", paths.root, "-f", str(tmp_path), "--verbose", "0", "--final-eval-episodes", "0", "--eval-freq", "0"])
    assert second["num_timesteps"] == 4 * ROLLOUT  # what the uninterrupted run reaches
    assert second["run_folder"].endswith("spread_2")
    # the cost of the run is both processes' (benchmark reports and CPU-hours read wall_time_s)
    assert second["wall_time_s"] == pytest.approx(first["wall_time_s"] + second["process_wall_time_s"], abs=0.11)
    assert second["process_wall_time_s"] < second["wall_time_s"]
    assert all(th.equal(seen["networks"][k], saved[k]) for k in saved)
    from edrd_sb3.sb3.policies import load_vecnormalize

    # Restored statistics, as at the start of the rollout the interruption dropped (exact resume: learn() does not
    # reset the env, so no observation is added)
    assert seen["obs_count"] == pytest.approx(load_vecnormalize(paths.vecnormalize).obs_rms.count)
    assert first["exact_resume"] is True and second["exact_resume"] is True
    resumed_config = yaml.safe_load(open(RunPaths(second["run_folder"], "spread").config))
    assert resumed_config == yaml.safe_load(open(paths.config))  # hyperparameters carried over


@pytest.mark.slow
def test_a_continued_run_holds_the_whole_learning_curve_and_plot_shows_it_once(tmp_path, tiny_demos, monkeypatch, capsys):
    evals = ["--eval-freq", str(ROLLOUT), "--eval-episodes", "1"]
    with monkeypatch.context() as patch:
        patch.setattr(experiment, "StopOnRequestCallback", _RaiseAt)
        first = run(tmp_path, tiny_demos, *evals)
    second = train.main(["-i", first["run_folder"], "-f", str(tmp_path), "--verbose", "0", "--final-eval-episodes", "0", *evals])
    timesteps = np.load(RunPaths(second["run_folder"], "spread").evaluations)["timesteps"]
    assert timesteps.tolist() == [0, ROLLOUT, 2 * ROLLOUT, 3 * ROLLOUT, 4 * ROLLOUT]  # step 0 once, not again at -i
    from edrd_sb3.zoo.runs import find_run

    runs = {i: find_run(str(tmp_path), "ppo", "spread", i) for i in (1, 2)}
    assert curves.superseded_runs(runs) == {1: 2}
    assert curves.superseded_runs({1: runs[1]}) == {}  # alone, the first run is still plotted
    # so is its training statistics' history: the first process's rows, then the continued run's
    d_agent = curves.load_progress_curve(runs[2], 2, "ppo", "edrd/d_agent")
    assert d_agent.timesteps.tolist() == [ROLLOUT, 2 * ROLLOUT, 3 * ROLLOUT, 4 * ROLLOUT]
    assert d_agent.team_return[:2].tolist() == curves.load_progress_curve(runs[1], 1, "ppo", "edrd/d_agent").team_return.tolist()
    from edrd_sb3 import plot

    capsys.readouterr()
    png = plot.main(["-f", str(tmp_path), "--algo", "ppo", "--env", "spread", "--key", "edrd/d_agent", "edrd/share/0",
                     "-o", str(tmp_path / "d.png")])
    assert capsys.readouterr().out.count("was continued by run 2") == 1  # said once, not once per panel
    from PIL import Image

    one = plot.main(["-f", str(tmp_path), "--algo", "ppo", "--env", "spread", "-o", str(tmp_path / "r.png")])
    with Image.open(png) as two_panels, Image.open(one) as one_panel:  # stacked: taller than the team return's
        assert two_panels.size[1] > one_panel.size[1] and two_panels.size[0] == one_panel.size[0]
    with pytest.raises(KeyError, match="edrd/d_expert"):  # a wrong key: the message lists the keys there are
        plot.main(["-f", str(tmp_path), "--algo", "ppo", "--env", "spread", "--key", "edrd/d_agnet", "-o", str(tmp_path / "x.png")])
    # a copy of the folder (the two parts moved together) is the same history, and several folders plot together:
    # one line per folder with --group-by none, one curve of two seeds by reward mode
    copy = tmp_path.with_name(tmp_path.name + "_copy")
    shutil.copytree(tmp_path, copy)
    copied = find_run(str(copy), "ppo", "spread", 2)
    assert copied.chain() == [os.path.join(str(copy), "ppo", "spread_1"), copied.root]
    assert curves.load_progress_curve(copied, 2, "ppo", "edrd/d_agent").timesteps.tolist() == d_agent.timesteps.tolist()
    capsys.readouterr()
    both = ["-f", str(tmp_path), str(copy), "--algo", "ppo", "--env", "spread", "--key", "edrd/d_agent", "-o", str(copy / "d.png")]
    plot.main(both + ["--group-by", "none"])
    assert "Saved 2 curve(s) from 2 run(s)" in capsys.readouterr().out
    plot.main(both)
    assert "Saved 1 curve(s) from 2 run(s)" in capsys.readouterr().out


@pytest.mark.slow
def test_sigterm_saves_and_exits_with_the_shells_code(tmp_path, tiny_demos):
    cmd = [sys.executable, "-m", "edrd_sb3.train", "--algo", "a2c", "--env", "spread", "-n", "10000000", "-f", str(tmp_path),
           "--demos", tiny_demos, "--verbose", "0", "--eval-freq", "0", "-params", "n_envs:2", "n_steps:5"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    monitor = os.path.join(str(tmp_path), "a2c", "spread_1", "monitor.csv")
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if os.path.isfile(monitor) and len(open(monitor).readlines()) > 4:  # a few episodes done: training runs
            break
        time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=120)
    assert proc.returncode == 143, out  # 128 + SIGTERM, so a scheduler does not read "finished"
    paths = RunPaths(os.path.join(str(tmp_path), "a2c", "spread_1"), "spread")
    assert "SIGTERM received" in out and "Continue with" in out
    assert os.path.isfile(paths.interrupted_model) and os.path.isfile(paths.discriminator)
    assert saved_timesteps(paths.interrupted_model) % (2 * 3 * 5) == 0
    assert not os.path.isfile(paths.final_model)


def test_recurrent_ppo_smoke_with_bc(tmp_path, tiny_demos):
    summary = run(tmp_path, tiny_demos, "--bc-epochs", "1", "-params", "policy_kwargs.lstm_hidden_size:8", algo="ppo_lstm", n=ROLLOUT)
    assert summary["algo"] == "recurrent_ppo" and summary["num_timesteps"] == ROLLOUT
    assert os.path.isfile(os.path.join(summary["run_folder"], "spread.zip"))


def test_chunk_length_gives_fresh_and_continued_recurrent_runs_fixed_length_sequences(tmp_path, tiny_demos, monkeypatch):
    from edrd_sb3.sb3.recurrent import ChunkedSequencesMixin

    buffers = []
    original = experiment.chunk_training_sequences

    def record(model, chunk_length):
        original(model, chunk_length)
        buffers.append((type(model.rollout_buffer), model.rollout_buffer.chunk_length))

    monkeypatch.setattr(experiment, "chunk_training_sequences", record)
    extra = ("-params", "policy_kwargs.lstm_hidden_size:8", "chunk_length:rollout")
    with monkeypatch.context() as patch:
        patch.setattr(experiment, "StopOnRequestCallback", _RaiseAt)
        first = run(tmp_path, tiny_demos, *extra, algo="recurrent_ppo")
    second = train.main(["-i", first["run_folder"], "-f", str(tmp_path), "--verbose", "0", "--final-eval-episodes", "0", "--eval-freq", "0"])
    assert second["num_timesteps"] == 4 * ROLLOUT
    # "rollout" = n_steps (32 here), on the fresh and on the continued model (the buffer is not saved)
    assert [(issubclass(cls, ChunkedSequencesMixin), k) for cls, k in buffers] == [(True, 32), (True, 32)]
    assert yaml.safe_load(open(RunPaths(second["run_folder"], "spread").config))["chunk_length"] == "rollout"


def test_a2c_gail_smoke(tmp_path, tiny_demos):
    summary = run(tmp_path, tiny_demos, "--reward", "gail", algo="a2c", n=ROLLOUT)
    assert summary["reward"] == "gail" and summary["num_timesteps"] == ROLLOUT
    assert "discriminator_d_expert" in summary


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--env", "sprad"], "Did you mean 'spread'"),
        (["--env", "spread", "-params", "n_stepz:3"], "Valid keys"),
        (["--env", "spread", "-params", "gamma:__import__('os').system('touch pwned')"], "never evaluated"),
    ],
)
def test_configuration_mistakes_end_with_one_error_line_and_no_run_folder(tmp_path, monkeypatch, capsys, extra, message):
    monkeypatch.setattr(sys, "argv", ["train", "-f", str(tmp_path), *extra])
    with pytest.raises(SystemExit) as exit_info:
        train.cli()
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("python -m edrd_sb3.train: error:") and message in err
    assert os.listdir(tmp_path) == []


def _parameters(summary):
    from stable_baselines3 import PPO

    policy = PPO.load(summary["model"]).policy.state_dict()
    disc = th.load(os.path.join(summary["run_folder"], "discriminator.pt"), weights_only=True)["networks"]
    return list(policy.values()) + list(disc.values())


@pytest.mark.parametrize("num_cpus", [0, 2])
def test_the_same_seed_gives_a_bit_identical_run_and_another_seed_does_not(tmp_path, tiny_demos, num_cpus):
    cpus = ["--num-cpus", str(num_cpus)]
    first = _parameters(run(tmp_path, tiny_demos, "--seed", "7", *cpus, n=2 * ROLLOUT))
    again = _parameters(run(tmp_path, tiny_demos, "--seed", "7", *cpus, n=2 * ROLLOUT))
    other = _parameters(run(tmp_path, tiny_demos, "--seed", "8", *cpus, n=2 * ROLLOUT))
    assert all(th.equal(a, b) for a, b in zip(first, again))
    assert not all(th.equal(a, b) for a, b in zip(first, other))


def test_both_vec_backends_train_the_same_model_and_the_run_records_which(tmp_path, tiny_demos):
    """The batched MPE env (the default) and SuperSuit's copies give the same episodes, so the same run."""
    batched = run(tmp_path, tiny_demos, n=2 * ROLLOUT)
    supersuit = run(tmp_path, tiny_demos, "--vec-backend", "supersuit", n=2 * ROLLOUT)
    assert all(th.equal(a, b) for a, b in zip(_parameters(batched), _parameters(supersuit)))
    for summary, backend in ((batched, "batched"), (supersuit, "supersuit")):
        assert yaml.safe_load(open(RunPaths(summary["run_folder"], "spread").args))["vec_backend"] == backend


def test_team_mode_needs_no_demonstrations(tmp_path):
    summary = train.main(
        ["--algo", "ppo", "--env", "spread", "-n", str(ROLLOUT), "-f", str(tmp_path), "--reward", "team", "--verbose", "0",
         "--eval-freq", "0", "--final-eval-episodes", "0", *TINY, *TINY_PPO]
    )
    paths = RunPaths(summary["run_folder"], "spread")
    assert os.path.isfile(paths.final_model)
    assert not os.path.exists(paths.demonstrations) and not os.path.exists(paths.discriminator)


def test_checkpoints_only_count_trained_steps_so_a_resume_ends_on_budget(tmp_path, tiny_demos):
    summary = run(tmp_path, tiny_demos, "--save-freq", str(ROLLOUT + 30), n=3 * ROLLOUT)
    paths = RunPaths(summary["run_folder"], "spread")
    steps = [saved_timesteps(p) for p in paths.checkpoints()]
    assert steps == [2 * ROLLOUT, 3 * ROLLOUT]  # at the first rollout boundary after each multiple
    # as after a SIGKILL: continue from the first checkpoint, up to the same budget
    os.remove(paths.final_model)
    os.remove(paths.checkpoint(3 * ROLLOUT))
    again = train.main(["-i", paths.checkpoint(2 * ROLLOUT), "--verbose", "0", "--final-eval-episodes", "0", "--eval-freq", "0"])
    assert again["num_timesteps"] == 3 * ROLLOUT
    assert os.path.dirname(again["run_folder"]) == os.path.dirname(paths.root)  # next to the run it continues


class _StopAt(StopOnRequestCallback):
    """Requests a stop in the middle of the third rollout, like a SIGTERM would."""

    def _on_step(self) -> bool:
        if self.num_timesteps >= 2 * ROLLOUT + 60:
            self.stop.requested = "SIGTERM"
        return super()._on_step()


def _fingerprint(summary):
    """SHA-256 of the final policy's and discriminator's tensors, and the final mean team return."""
    import hashlib
    import zipfile

    with zipfile.ZipFile(summary["model"]) as saved:
        tensors = list(th.load(io.BytesIO(saved.read("policy.pth")), weights_only=True).values())
    disc = os.path.join(summary["run_folder"], "discriminator.pt")
    if os.path.isfile(disc):
        tensors += list(th.load(disc, weights_only=True)["networks"].values())
    digest = hashlib.sha256(b"".join(t.numpy().tobytes() for t in tensors)).hexdigest()
    return digest, summary.get("final_mean_team_return")


def _continue(tmp_path, path, final_eval=2):
    return train.main(["-i", path, "-f", str(tmp_path), "--verbose", "0", "--final-eval-episodes", str(final_eval), "--eval-freq", "0"])


@pytest.mark.parametrize(
    "algo, reward",
    [
        ("ppo", "edrd"),
        pytest.param("ppo", "team", marks=pytest.mark.slow),
        ("recurrent_ppo", "edrd"),
        pytest.param("recurrent_ppo", "team", marks=pytest.mark.slow),
    ],
)
def test_a_run_continued_from_a_checkpoint_or_an_interruption_equals_the_uninterrupted_run(tmp_path, tiny_demos, monkeypatch, algo, reward):
    extra = ("--reward", reward, "--seed", "3", "--final-eval-episodes", "2")
    whole = run(tmp_path / "whole", tiny_demos, *extra, "--save-freq", str(2 * ROLLOUT), algo=algo)
    paths = RunPaths(whole["run_folder"], "spread")
    assert whole["exact_resume"] is True and os.path.isfile(paths.checkpoint_training_state(2 * ROLLOUT))
    from_checkpoint = _continue(tmp_path / "whole", paths.checkpoint(2 * ROLLOUT))
    with monkeypatch.context() as patch:
        patch.setattr(experiment, "StopOnRequestCallback", _StopAt)
        stopped = run(tmp_path / "stopped", tiny_demos, *extra, algo=algo)
    assert stopped["interrupted"] == "SIGTERM" and saved_timesteps(stopped["model"]) == 2 * ROLLOUT
    from_interruption = _continue(tmp_path / "stopped", stopped["run_folder"])
    expected = _fingerprint(whole)
    assert _fingerprint(from_checkpoint) == expected and _fingerprint(from_interruption) == expected
    assert from_checkpoint["exact_resume"] is True and from_interruption["exact_resume"] is True


def test_an_older_snapshot_and_subprocess_copies_continue_as_an_approximation_and_say_so(tmp_path, tiny_demos, capsys):
    whole = run(tmp_path, tiny_demos, "--save-freq", str(ROLLOUT), n=2 * ROLLOUT)
    paths = RunPaths(whole["run_folder"], "spread")
    os.remove(paths.checkpoint_training_state(ROLLOUT))  # as a snapshot written before training states existed
    capsys.readouterr()
    again = train.main(["-i", paths.checkpoint(ROLLOUT), "--verbose", "0", "--final-eval-episodes", "0", "--eval-freq", "0"])
    assert again["num_timesteps"] == 2 * ROLLOUT and again["exact_resume"] is False
    assert _fingerprint(again)[0] != _fingerprint(whole)[0]  # reseeded: the same budget, another model
    assert "has no training state" in capsys.readouterr().out
    spread_out = run(tmp_path, tiny_demos, "--num-cpus", "2", "--save-freq", str(ROLLOUT), n=ROLLOUT)
    warnings = [line for line in capsys.readouterr().out.splitlines() if line.startswith("Warning: exact resume off")]
    assert len(warnings) == 1 and "subprocesses" in warnings[0]
    assert spread_out["exact_resume"] is False
    assert not os.path.exists(RunPaths(spread_out["run_folder"], "spread").checkpoint_training_state(ROLLOUT))


@pytest.mark.slow
@pytest.mark.parametrize("roll_in", [False, True])
def test_a_formation_rmappo_run_continued_from_a_checkpoint_equals_the_uninterrupted_run(tmp_path, roll_in):
    # 4 copies x 3 agents x 48 steps: 576 timesteps per rollout; with roll-in the guide's steps count in the budget
    params = ["n_envs:4", "n_steps:48", "batch_size:288", "n_epochs:2", *(["roll_in.enabled:True", "roll_in.horizon:8"] if roll_in else [])]
    whole = train.main([
        "--algo", "rmappo", "--env", "formation-32-0.05", "-n", "6000" if roll_in else "2304", "--save-freq", "1152",
        "-f", str(tmp_path), "--verbose", "0", "--eval-freq", "0", "--final-eval-episodes", "3", "-params", *params,
    ])
    again = _continue(tmp_path, RunPaths(whole["run_folder"], "formation-32-0.05").checkpoint(1152), final_eval=3)
    assert _fingerprint(again) == _fingerprint(whole) and again["exact_resume"] is True
    assert ("guide_timesteps" in again) == roll_in and again.get("guide_timesteps") == whole.get("guide_timesteps")


def test_a_roll_in_run_whose_copies_cannot_be_restored_continues_its_schedule_from_roll_in_json(tmp_path, monkeypatch, capsys):
    """Env copies that cannot be pickled (SMAX keeps its episodes in JAX) do not bring the roll-in schedule back with
    the training state, so the continued run reads roll_in.json, and its guide keeps playing."""
    params = ["n_envs:4", "n_steps:48", "batch_size:288", "n_epochs:2", "roll_in.enabled:True", "roll_in.horizon:8"]
    whole = train.main([
        "--algo", "rmappo", "--env", "formation-32-0.05", "-n", "3000", "--save-freq", "1152", "-f", str(tmp_path),
        "--verbose", "0", "--eval-freq", "0", "--final-eval-episodes", "0", "-params", *params,
    ])
    monkeypatch.setattr(experiment, "exact_resume_blocker", lambda venv: "its copies keep their episodes outside Python")
    capsys.readouterr()
    again = _continue(tmp_path, RunPaths(whole["run_folder"], "formation-32-0.05").checkpoint(1152), final_eval=0)
    assert "Roll-in: continuing at horizon" in capsys.readouterr().out and again["exact_resume"] is False
    assert again["guide_timesteps"] > 0


def test_an_interruption_during_an_update_saves_no_training_state(tmp_path, tiny_demos, monkeypatch, capsys):
    from stable_baselines3 import PPO

    original, calls = PPO.train, []

    def train_then_interrupt(self):
        calls.append(1)
        if len(calls) == 2:  # a second Ctrl-C in the middle of the second update
            raise KeyboardInterrupt
        original(self)

    monkeypatch.setattr(PPO, "train", train_then_interrupt)
    stopped = run(tmp_path, tiny_demos)
    assert stopped["interrupted"] == "KeyboardInterrupt" and stopped["exact_resume"] is False
    assert "interrupted outside a rollout" in capsys.readouterr().out
    paths = RunPaths(stopped["run_folder"], "spread")
    assert os.path.isfile(paths.interrupted_model) and not os.path.exists(paths.interrupted_training_state)
