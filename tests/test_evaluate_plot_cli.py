"""``python -m edrd_sb3.evaluate`` on a tiny run folder and ``python -m edrd_sb3.plot`` on fake results."""

import io
import json
import os

import numpy as np
import pytest
import yaml
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3 import EDRDRewardWrapper, collect_demonstrations, make_vec_env
from edrd_sb3 import evaluate, plot
from edrd_sb3.zoo.runs import vecnormalize_for_model
from edrd_sb3.zoo.runs import RunPaths, find_run, new_run, read_run_yaml, run_env_kwargs
from edrd_sb3.zoo import curves

ENV_KWARGS = {"max_cycles": 5}


@pytest.fixture(scope="module")
def log_folder(tmp_path_factory):
    """logs/ppo/spread_1 with a tiny EDRD-trained PPO, its VecNormalize, args.yml and monitor.csv."""
    logs = tmp_path_factory.mktemp("logs")
    paths = new_run(str(logs), "ppo", "spread")
    demos = collect_demonstrations("spread", 20, env_kwargs=ENV_KWARGS, progress=False)
    venv, layout = make_vec_env("spread", n_envs=2, seed=0, env_kwargs=ENV_KWARGS, monitor_file=paths.monitor)
    venv = VecNormalize(EDRDRewardWrapper(venv, demos, layout=layout))
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=24, n_epochs=1, seed=0, device="cpu")
    model.learn(96)
    model.save(paths.final_model)
    venv.save(paths.vecnormalize)
    venv.close()
    # as train.py writes them: the raw --env-kwargs strings in args.yml, the resolved dict in config.yml
    with open(paths.args, "w") as f:
        yaml.safe_dump({"algo": "ppo", "env": "spread", "reward": None, "env_kwargs": ["max_cycles:5"]}, f)
    with open(paths.config, "w") as f:
        yaml.safe_dump({"env_kwargs": ENV_KWARGS, "edrd": {"mode": "edrd"}}, f)
    return logs


def test_evaluate_prints_the_table(log_folder, tmp_path):
    out = io.StringIO()
    gif = tmp_path / "episode.gif"
    results = evaluate.main(
        ["--algo", "ppo", "--env", "spread", "-f", str(log_folder), "-n", "3", "--gif", str(gif)], out=out
    )
    text = out.getvalue()
    for row in ("team return", "per-agent return", "episode length", "landmarks_covered", "collisions"):
        assert row in text
    assert "per-agent return equals the team return" in text
    assert "(+ vecnormalize.pkl)" in text
    assert results["team_return"].shape == (3,)
    assert results["ep_length"].tolist() == [5, 5, 5]  # env kwargs were read from args.yml
    from PIL import Image

    with Image.open(gif) as image:
        assert image.format == "GIF" and image.n_frames >= 2


def test_best_model_is_evaluated_with_its_own_statistics(tmp_path):
    paths = RunPaths(str(tmp_path), "spread")
    for path in (paths.best_model, paths.vecnormalize, paths.best_vecnormalize):
        open(path, "w").close()
    assert vecnormalize_for_model(paths.best_model) == paths.best_vecnormalize
    assert vecnormalize_for_model(paths.final_model) == paths.vecnormalize
    os.remove(paths.best_vecnormalize)  # runs saved before best models kept their own statistics
    assert vecnormalize_for_model(paths.best_model) == paths.vecnormalize


def test_evaluate_says_which_models_exist(log_folder):
    with pytest.raises(FileNotFoundError, match=r"spread\.zip"):
        evaluate.main(["--algo", "ppo", "--env", "spread", "-f", str(log_folder), "--load-best"], out=io.StringIO())


def write_fake_run(logs, mode, seed, evaluations=True):
    paths = new_run(str(logs), "ppo", "spread")
    with open(paths.args, "w") as f:  # train.py leaves reward None unless --reward was given
        yaml.safe_dump({"reward": mode if mode != "team" else None, "seed": seed}, f)
    with open(paths.config, "w") as f:
        yaml.safe_dump({"edrd": {"mode": mode}}, f)
    rng = np.random.default_rng(seed)
    timesteps = np.arange(1, 6) * 1000
    if evaluations:
        results = -50.0 + timesteps[:, None] / 200.0 + rng.normal(0, 2, (5, 4))
        np.savez(paths.evaluations, timesteps=timesteps, results=results, ep_lengths=np.full((5, 4), 25))
    else:
        with open(paths.monitor, "w") as f:
            f.write("#" + json.dumps({"t_start": 0.0, "env_id": "team"}) + "\nr,l,t\n")
            f.writelines(f"{-50 + i:.1f},25,{i}.0\n" for i in range(30))
    return paths


def test_plot_writes_a_png(tmp_path):
    logs = tmp_path / "logs"
    for mode in ("edrd", "team"):
        for seed in range(2):
            write_fake_run(logs, mode, seed)
    write_fake_run(logs, "gail", 0, evaluations=False)  # falls back to monitor.csv
    output = tmp_path / "curves.png"
    plot.main(["-f", str(logs), "--algo", "ppo", "--env", "spread", "-o", str(output)])
    data = output.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000
    loaded = [curves.load_curve(find_run(str(logs), "ppo", "spread", i), i, "ppo", "spread") for i in (1, 5)]
    assert loaded[0].source == "evaluations" and loaded[0].reward == "edrd"
    assert curves.run_reward_mode(find_run(str(logs), "ppo", "spread", 3)) == "team"  # from config.yml
    assert loaded[1].source == "monitor" and loaded[1].timesteps[-1] == 30 * 25 * 3  # team steps x 3 agents


def test_plot_labels_must_match_the_curves(tmp_path):
    logs = tmp_path / "logs"
    write_fake_run(logs, "edrd", 0)
    write_fake_run(logs, "team", 0)
    with pytest.raises(ValueError, match="2 curves"):
        plot.main(["-f", str(logs), "--algo", "ppo", "--env", "spread", "--labels", "only-one", "-o", str(tmp_path / "x.png")])



def test_run_yaml_reader(tmp_path):
    paths = RunPaths(str(tmp_path), "spread")
    assert paths.read_args() == {} and paths.read_config() == {}  # missing files
    (tmp_path / "args.yml").write_text("")
    assert paths.read_args() == {}
    (tmp_path / "args.yml").write_text(yaml.safe_dump({"env_kwargs": ["N:4"]}))
    (tmp_path / "config.yml").write_text(yaml.safe_dump({"env_kwargs": {"N": 3, "max_cycles": 5}}))
    assert run_env_kwargs(paths) == {"N": 4, "max_cycles": 5}  # args.yml wins over config.yml
    (tmp_path / "config.yml").write_text("- a list\n")
    with pytest.raises(ValueError, match="must hold a mapping"):
        read_run_yaml(paths.config)


def _copy_run(log_folder, tmp_path):
    import shutil

    logs = tmp_path / "logs"
    shutil.copytree(log_folder, logs)
    return logs, RunPaths(str(logs / "ppo" / "spread_1"), "spread")


def test_evaluate_refuses_raw_observations_for_a_normalised_run(log_folder, tmp_path):
    logs, paths = _copy_run(log_folder, tmp_path)
    with open(paths.config, "w") as f:
        yaml.safe_dump({"env_kwargs": ENV_KWARGS, "normalize": {"norm_obs": True}, "edrd": {"mode": "edrd"}}, f)
    os.remove(paths.vecnormalize)
    argv = ["--algo", "ppo", "--env", "spread", "-f", str(logs), "-n", "1"]
    with pytest.raises(FileNotFoundError, match="trained on normalised observations.*--no-norm"):
        evaluate.main(argv, out=io.StringIO())
    out = io.StringIO()
    evaluate.main(argv + ["--no-norm"], out=out)  # insisting works, and says nothing is normalised
    assert "vecnormalize.pkl" not in out.getvalue()


def test_collect_with_an_expert_model_refuses_without_its_statistics(log_folder, tmp_path):
    from edrd_sb3 import collect

    logs, paths = _copy_run(log_folder, tmp_path)
    with open(paths.config, "w") as f:
        yaml.safe_dump({"normalize": True}, f)
    os.remove(paths.vecnormalize)
    argv = ["--env", "spread", "--env-kwargs", "max_cycles:5", "-n", "5", "--expert", paths.final_model,
            "-o", str(tmp_path / "d.npz"), "--no-progress"]
    with pytest.raises(FileNotFoundError, match="--no-norm"):
        collect.main(argv)
    collect.main(argv + ["--no-norm"])
    assert os.path.isfile(tmp_path / "d.npz")


def test_plot_and_evaluate_skip_runs_that_never_finished(log_folder, tmp_path, capsys):
    logs, paths = _copy_run(log_folder, tmp_path)
    stopped = new_run(str(logs), "ppo", "spread")  # spread_2: folder and monitor header, no episode, no model
    with open(stopped.monitor, "w") as f:
        f.write('#{"t_start": 0, "env_id": "team"}\nr,l,t\n')
    out = io.StringIO()
    results = evaluate.main(["--algo", "ppo", "--env", "spread", "-f", str(logs), "-n", "1"], out=out)
    assert "Skipping" in out.getvalue() and "spread_2" in out.getvalue() and results["team_return"].shape == (1,)
    plot.main(["-f", str(logs), "--algo", "ppo", "--env", "spread", "-o", str(tmp_path / "c.png")])
    printed = capsys.readouterr().out
    assert "Skipping" in printed and "spread_2" in printed and os.path.isfile(tmp_path / "c.png")
