"""Demonstrations: round trip, validation against envs, every bad-input error, collection filters."""

import dataclasses
import json

import numpy as np
import pytest

from edrd_sb3 import collect_demonstrations, load_demonstrations, make_vec_env, save_demonstrations
from edrd_sb3.collect import main as collect_main
from edrd_sb3.data.recorder import select_episodes
from edrd_sb3.data.demonstrations import DemonstrationError, Demonstrations
from edrd_sb3.envs.registry import EnvSpec, get_env_spec, make_parallel_env, register_env
from edrd_sb3.experts import CommunicationExpert

from conftest import make_demos


def test_round_trip_without_pickle(tmp_path):
    demos = make_demos(50)
    path = save_demonstrations(str(tmp_path / "d"), demos)
    assert path.endswith(".npz")
    loaded = load_demonstrations(path)
    np.testing.assert_array_equal(loaded.obs, demos.obs)
    np.testing.assert_array_equal(loaded.actions, demos.actions)
    np.testing.assert_array_equal(loaded.episode, demos.episode)
    assert loaded.meta["format_version"] == 1 and loaded.meta["agent_names"] == demos.meta["agent_names"]
    with np.load(path, allow_pickle=False) as data:  # readable by anyone, no pickle inside
        assert json.loads(str(data["meta"]))["package_version"]


def test_pairs_of_agents_selects_agents_and_rows():
    demos = make_demos(6)
    n, k = len(demos), demos.n_agents
    everything = demos.pairs_of_agents()
    assert everything["obs"].shape == (n * k, *demos.obs.shape[2:])
    np.testing.assert_array_equal(everything["obs"][k + 1], demos.obs[1, 1])  # row-major: rows, then agents
    rows = np.arange(n) % 2 == 1
    some = demos.pairs_of_agents([k - 1], rows=rows)
    np.testing.assert_array_equal(some["obs"], demos.obs[rows, k - 1])
    np.testing.assert_array_equal(some["actions"], demos.actions[rows, k - 1])
    assert len(demos.pairs_of_agents(rows=np.zeros(n, dtype=bool))["obs"]) == 0


def test_malformed_arrays_are_rejected():
    obs = np.zeros((10, 3, 4), np.float32)
    with pytest.raises(DemonstrationError, match="lengths differ"):
        Demonstrations(obs, np.zeros((9, 3), np.int64), np.zeros(10))
    with pytest.raises(DemonstrationError, match=r"\[N, n_agents, \*obs_shape\]"):
        Demonstrations(np.zeros((10, 4)), np.zeros((10, 3), np.int64), np.zeros(10))
    bad = obs.copy()
    bad[2, 0, 0] = np.nan
    with pytest.raises(DemonstrationError, match="NaN or inf values in 1 rows"):
        Demonstrations(bad, np.zeros((10, 3), np.int64), np.zeros(10))
    with pytest.raises(DemonstrationError, match="no demonstrations"):
        Demonstrations(obs[:0], np.zeros((0, 3), np.int64), np.zeros(0))


def test_validation_says_exactly_what_differs(team_env_factory):
    venv, _ = make_vec_env(team_env_factory, n_envs=1)
    from edrd_sb3.data.demonstrations import validate_against_env

    wrong_shape = Demonstrations(np.zeros((5, 3, 4), np.float32), np.zeros((5, 3), np.int64), np.zeros(5))
    with pytest.raises(DemonstrationError, match=r"observation shape: demos \(4,\), env \(3,\)"):
        validate_against_env(wrong_shape, venv)
    out_of_range = make_demos(5, action=7)
    with pytest.raises(DemonstrationError, match=r"env allows \[0, 2\]"):
        validate_against_env(out_of_range, venv)
    float_actions = Demonstrations(np.zeros((5, 3, 3), np.float32), np.zeros((5, 3), np.float32), np.zeros(5))
    with pytest.raises(DemonstrationError, match="must be integers"):
        validate_against_env(float_actions, venv)
    renamed = make_demos(5)
    renamed.meta["agent_names"] = ["a", "b", "c"]
    with pytest.raises(DemonstrationError, match="agent names differ"):
        validate_against_env(renamed, venv)


def test_validation_duck_types_vec_envs(team_env_factory):
    """Any env with spaces will do; a ``layout`` anywhere down its ``.venv`` chain adds the agent checks."""
    from types import SimpleNamespace

    from stable_baselines3.common.vec_env import VecNormalize

    from edrd_sb3.data.demonstrations import validate_against_env

    venv, layout = make_vec_env(team_env_factory, n_envs=1)
    two_agents = Demonstrations(np.zeros((5, 2, 3), np.float32), np.zeros((5, 2), np.int64), np.zeros(5))
    with pytest.raises(DemonstrationError, match="the demos have 2 agents per step, the env has 3"):
        validate_against_env(two_agents, VecNormalize(venv))
    bare = SimpleNamespace(observation_space=venv.observation_space, action_space=venv.action_space)
    validate_against_env(two_agents, bare)  # no layout: nothing to say about the agents
    with pytest.raises(DemonstrationError, match="the demos have 2 agents per step, the env has 3"):
        validate_against_env(two_agents, SimpleNamespace(**vars(bare), venv=SimpleNamespace(layout=layout)))


def test_loading_against_the_wrong_env_fails(tmp_path):
    path = save_demonstrations(str(tmp_path / "spread.npz"), collect_demonstrations("spread", 30, progress=False))
    assert len(load_demonstrations(path, env="spread")) == 30
    with pytest.raises(DemonstrationError, match="observation shape"):
        load_demonstrations(path, env="communication")


def test_missing_and_foreign_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="python -m edrd_sb3.collect"):
        load_demonstrations(str(tmp_path / "nope.npz"))
    foreign = tmp_path / "foreign.npz"
    np.savez(foreign, x=np.zeros(3))
    with pytest.raises(DemonstrationError, match="lacks the arrays"):
        load_demonstrations(str(foreign))
    pickled = tmp_path / "pickled.npz"
    np.savez(pickled, obs=np.array([{"a": 1}], dtype=object), actions=np.zeros(1), episode=np.zeros(1), meta=np.array("{}"))
    with pytest.raises(DemonstrationError, match="without pickle"):
        load_demonstrations(str(pickled))


def test_episode_filters():
    returns = [-10.0, -30.0, -5.0, -20.0]
    assert select_episodes(returns, None, None) == [0, 1, 2, 3]
    assert select_episodes(returns, -15.0, None) == [0, 2]
    assert select_episodes(returns, None, 0.5) == [0, 2]
    with pytest.raises(ValueError, match="top_frac"):
        select_episodes(returns, None, 1.5)
    assert select_episodes(returns, None, None, successful=[False, True, True, True]) == [1, 2, 3]
    assert select_episodes(returns, None, 0.5, successful=[False, True, True, True]) == [2, 3]


def test_collect_keeps_only_good_episodes():
    demos = collect_demonstrations("spread", 100, top_frac=0.5, seed=0, progress=False)
    kept = demos.meta["episode_returns"]
    assert len(demos) == 100
    assert len(kept) <= np.ceil(0.5 * demos.meta["n_episodes_run"])
    assert np.mean(kept) >= demos.meta["mean_return_all_episodes"]
    assert demos.obs.shape == (100, 3, 18) and demos.actions.dtype == np.int64


def test_collect_cli_writes_a_loadable_file(tmp_path, capsys):
    out = str(tmp_path / "comm.npz")
    collect_main(["--env", "communication", "-n", "40", "-o", out, "--no-progress", "--seed", "3"])
    assert "Saved 40 demonstrations" in capsys.readouterr().out
    demos = load_demonstrations(out, env="communication")
    assert demos.meta["agent_names"] == ["speaker_0", "listener_0"] and demos.meta["seed"] == 3


def test_collect_cli_with_a_saved_sb3_policy(tmp_path, capsys):
    from stable_baselines3 import PPO

    venv, _ = make_vec_env("spread", n_envs=2, seed=0)
    model_path = str(tmp_path / "policy.zip")
    PPO("MlpPolicy", venv, n_steps=16, batch_size=96, seed=0).learn(96).save(model_path)
    out = str(tmp_path / "from_policy.npz")
    collect_main(["--env", "spread", "--expert", model_path, "-n", "30", "-o", out, "--no-progress"])
    demos = load_demonstrations(out, env="spread")
    assert len(demos) == 30 and demos.meta["expert"].startswith("sb3:")


def test_collect_without_an_expert_says_what_to_do(team_env_factory):
    with pytest.raises(ValueError, match="no built-in expert"):
        collect_demonstrations(team_env_factory, 10, progress=False)


class _IdleOnOddSeeds(CommunicationExpert):
    """The scripted expert on even seeds; on odd ones every agent idles (action 0), so the listener never arrives."""

    def reset(self, env, observations, seed=None):
        super().reset(env, observations, seed)
        self.idle = seed is not None and seed % 2 == 1

    def act(self, observations):
        actions = super().act(observations)
        return {agent: 0 for agent in actions} if self.idle else actions


def test_an_env_with_a_success_metric_keeps_only_successful_episodes():
    spec = get_env_spec("communication")
    register_env(dataclasses.replace(spec, name="communication-success-test", success_metric="reached"), overwrite=True)
    env = make_parallel_env("communication-success-test")
    kept = collect_demonstrations("communication-success-test", 60, expert=_IdleOnOddSeeds(env), seed=0, progress=False)
    # Episodes 0, 2, 4 (seeds 0, 2, 4) reach the goal, 1 and 3 idle: 3 episodes of 25 steps kept of 5 run.
    assert kept.meta["n_episodes_run"] == 5 and len(kept.meta["episode_returns"]) == 3
    assert kept.meta["filter"]["successful_only"] == "reached" and kept.meta["success_rate_all_episodes"] == 0.6
    everything = collect_demonstrations(
        "communication-success-test", 60, expert=_IdleOnOddSeeds(env), seed=0, progress=False, successful_only=False
    )
    assert everything.meta["n_episodes_run"] == 3 and everything.meta["filter"]["successful_only"] is None
    assert everything.meta["episode_returns"][1] < min(kept.meta["episode_returns"])  # the idle episode was kept
    np.testing.assert_array_equal(kept.obs[:25], everything.obs[:25])  # both start with episode 0
    np.testing.assert_array_equal(kept.obs[25:50], collect_demonstrations(
        "communication-success-test", 50, expert=_IdleOnOddSeeds(env), seed=2, progress=False).obs[:25])
    with pytest.raises(ValueError, match="success_metric"):
        collect_demonstrations("spread", 10, successful_only=True, progress=False)
    with pytest.raises(ValueError, match="episode_metrics"):
        EnvSpec("no-metrics", spec.factory, success_metric="reached")
