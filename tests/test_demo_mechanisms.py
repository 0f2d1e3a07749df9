"""Demonstration mechanisms that add to the team reward's learning: the demonstration loss and the roll-in guide."""

import math
import os
import re
import runpy

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from sb3_contrib import RecurrentPPO
from stable_baselines3 import PPO

from edrd_sb3 import EDRDRewardWrapper, make_vec_env
from edrd_sb3.core.decomposition import potential_shaping
from edrd_sb3.core.schedules import EXPONENTIAL_FLOOR, decay_weight, next_roll_in_horizon
from edrd_sb3.data.recorder import collect_demonstrations
from edrd_sb3.envs.registry import get_env_spec
from edrd_sb3.sb3.callbacks import EDRDCallback
from edrd_sb3.sb3.demo_loss import DemoLossCallback, demonstration_windows
from edrd_sb3.sb3.roll_in import RollInCallback, RollInEnv, RollInSchedule, _roll_in_envs, attach_roll_in, roll_in_wrapper
from edrd_sb3.sb3.vec_env import PettingZooVecEnv, find_wrapper
from edrd_sb3.train import main as train_main
from edrd_sb3.zoo import hyperparams as hp


def test_decay_weights_start_at_one_and_reach_zero_at_until():
    assert decay_weight("constant", 0.3, 0.5) == 1.0 and decay_weight("constant", 0.51, 0.5) == 0.0
    assert decay_weight("linear", 0.0, 0.5) == 1.0
    assert decay_weight("linear", 0.25, 0.5) == pytest.approx(0.5)
    assert decay_weight("exponential", 0.5, 0.5) == pytest.approx(EXPONENTIAL_FLOOR)
    assert decay_weight("constant", 1.0, 1.0) == 1.0  # until 1: the run's last update keeps it
    assert decay_weight("exponential", 0.25, 0.5) == pytest.approx(math.sqrt(EXPONENTIAL_FLOOR))
    assert decay_weight("linear", 0.9, 1.0) == pytest.approx(0.1)
    with pytest.raises(ValueError, match="decay"):
        decay_weight("cosine", 0.1)
    with pytest.raises(ValueError, match="until"):
        decay_weight("linear", 0.1, 0.0)


def test_roll_in_horizon_shrinks_a_stage_on_success_and_never_passes_the_deadline():
    # 60 steps in 10 stages: 6 steps shorter once the target is reached
    assert next_roll_in_horizon(60, 60, success=0.8, target=0.5, stages=10, progress=0.0, until=0.75) == 54
    assert next_roll_in_horizon(60, 60, success=0.2, target=0.5, stages=10, progress=0.0, until=0.75) == 60
    assert next_roll_in_horizon(60, 60, success=float("nan"), target=0.5, stages=10, progress=0.0, until=0.75) == 60
    # half way to the deadline: at most half the start
    assert next_roll_in_horizon(60, 60, success=0.0, target=0.5, stages=10, progress=0.375, until=0.75) == 30
    assert next_roll_in_horizon(60, 60, success=0.0, target=0.5, stages=10, progress=0.8, until=0.75) == 0
    assert next_roll_in_horizon(3, 60, success=1.0, target=0.5, stages=10, progress=0.0, until=0.75) == 0


def test_demonstration_windows_start_the_lstm_at_the_window_and_at_episode_starts():
    episode = np.array([0, 0, 0, 1, 1, 1, 1])
    windows = demonstration_windows(episode, 50, 4, np.random.default_rng(0))
    rows, starts = windows["rows"], windows["starts"]
    assert rows.shape == starts.shape == (50, 4)
    assert (np.diff(rows, axis=1) == 1).all() and rows.max() < len(episode)
    assert (starts[:, 0] == 1).all()
    np.testing.assert_array_equal(starts[:, 1:], (episode[rows[:, 1:]] != episode[rows[:, :-1]]).astype(np.float32))


@pytest.fixture(scope="module")
def spread_demos():
    return collect_demonstrations("spread", 200, seed=0)


def _demo_nll(model, callback):
    with th.no_grad():
        return float(callback.demonstration_nll())


@pytest.mark.parametrize("algo", [PPO, RecurrentPPO])
def test_the_demonstration_loss_pulls_the_policy_towards_the_expert(spread_demos, algo):
    """One PPO update with the demonstration loss leaves the expert's actions likelier than the same update without."""
    nll = {}
    for coef in (0.0, 20.0):
        venv, _ = make_vec_env("spread", n_envs=2, seed=0)
        policy = "MlpPolicy" if algo is PPO else "MlpLstmPolicy"
        model = algo(policy, venv, n_steps=32, batch_size=64, n_epochs=4, learning_rate=3e-3, seed=0, device="cpu")
        callback = DemoLossCallback(spread_demos, coef=coef, decay="constant", until=1.0, batch_size=64, seq_length=8, seed=0)
        model.learn(192, callback=callback)  # one rollout of 2 copies x 3 agents x 32 steps, one update
        probe = DemoLossCallback(spread_demos, batch_size=2000, seq_length=25, seed=1)
        probe.init_callback(model)
        nll[coef] = _demo_nll(model, probe)
    assert nll[20.0] < nll[0.0] - 0.01


def test_the_demonstration_loss_refuses_demonstrations_of_another_env(spread_demos):
    venv, _ = make_vec_env("communication", n_envs=1, seed=0)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=8, device="cpu")
    with pytest.raises(ValueError, match="demonstrations observe"):
        DemoLossCallback(spread_demos).init_callback(model)


def _roll_in_vec_env(horizon, n_envs=2):
    spec = get_env_spec("formation-32-0.05")
    venv, layout = make_vec_env("formation-32-0.05", n_envs=n_envs, seed=0, par_env_wrapper=roll_in_wrapper(spec))
    schedule = RollInSchedule(horizon=horizon, seed=0)
    attach_roll_in(find_wrapper(venv, PettingZooVecEnv).venv, schedule, spec.make_expert)
    return venv, layout, schedule


def test_the_guide_plays_the_first_steps_of_each_episode_unseen(monkeypatch):
    venv, _, schedule = _roll_in_vec_env(horizon=8)
    draws = []
    original = RollInSchedule.draw
    monkeypatch.setattr(RollInSchedule, "draw", lambda self: draws.append(original(self)) or draws[-1])
    venv.reset()
    envs = _roll_in_envs(find_wrapper(venv, PettingZooVecEnv).venv)
    assert len(envs) == 2 and all(isinstance(e, RollInEnv) for e in envs)
    # each copy starts the learner where the guide stopped: its clock is at the drawn roll-in
    assert [e.env.unwrapped._t for e in envs] == draws[-2:]
    assert schedule.guide_steps == sum(draws[-2:]) > 0


def test_roll_in_is_refused_for_an_env_without_an_expert():
    spec = get_env_spec("spread")
    spec_without = type(spec)(name="no-expert", factory=spec.factory, default_kwargs=spec.default_kwargs)
    with pytest.raises(ValueError, match="no built-in expert"):
        roll_in_wrapper(spec_without)


def test_the_guides_timesteps_count_in_the_budget():
    venv, layout, schedule = _roll_in_vec_env(horizon=20)
    callback = RollInCallback(schedule, layout.n_agents, budget=3000)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=48, n_epochs=1, seed=0, device="cpu")
    model.learn(100_000, callback=callback)
    total = model.num_timesteps + callback.guide_timesteps
    assert callback.guide_timesteps > 0
    assert 3000 <= total < 3000 + 20 * layout.n_agents * 2 + venv.num_envs  # stopped at the step that crossed it


def test_zoo_blocks_of_the_mechanisms_are_checked_before_anything_runs():
    params = hp.load_hyperparams("ppo", "spread", overrides=hp.parse_overrides(["demo_loss.coef:0.5", "roll_in.enabled:True"]))
    assert params["demo_loss"]["coef"] == 0.5 and params["demo_loss"]["decay"] == "linear"
    assert params["roll_in"]["enabled"] is True and params["roll_in"]["horizon"] is None
    with pytest.raises(hp.HyperparameterError, match="Unknown demo_loss settings"):
        hp.load_hyperparams("ppo", "spread", overrides=hp.parse_overrides(["demo_loss.lambda:0.5"]))
    with pytest.raises(hp.HyperparameterError, match="cosine"):
        hp.load_hyperparams("ppo", "spread", overrides=hp.parse_overrides(["demo_loss.decay:cosine"]))


def test_potential_shaping_changes_a_return_by_the_first_potential_alone():
    rng = np.random.default_rng(0)
    gamma, phi = 0.9, rng.uniform(0, 1, size=6)  # Phi(o_0..o_5); the episode ends after the step from o_5
    rewards = rng.normal(size=6)
    done = np.array([False] * 5 + [True])
    shaping = potential_shaping(phi, np.append(phi[1:], rng.uniform()), done, gamma)
    discounts = gamma ** np.arange(6)
    assert np.dot(discounts, rewards + shaping) == pytest.approx(np.dot(discounts, rewards) - phi[0])
    assert potential_shaping(phi, phi, done, gamma, active=np.zeros(6, dtype=bool)).tolist() == [0.0] * 6


def test_the_potential_mode_keeps_the_team_reward_and_adds_the_shaping_of_a_state_only_discriminator(spread_demos):
    def run(coef):
        venv, layout = make_vec_env("spread", n_envs=2, seed=0)
        wrapper = EDRDRewardWrapper(venv, spread_demos, layout=layout, mode="potential", shaping_coef=coef, gamma=0.9, seed=0)
        assert wrapper.reward_model.discriminators.action_space == spaces.Discrete(1)
        wrapper.reset()
        rng = np.random.default_rng(0)
        rewards, team, shaping = [], [], []
        for _ in range(30):
            actions = rng.integers(0, venv.action_space.n, size=venv.num_envs)
            phi = wrapper._phi
            _, r, dones, infos = wrapper.step(actions)
            shaping.append(0.9 * np.where(dones, 0.0, wrapper._phi) - phi)  # the reset observation's D is kept
            rewards.append(r)
            team.append([info["team_reward"] for info in infos])
        return np.array(rewards), np.array(team), np.array(shaping)

    plain, team, _ = run(0.0)
    np.testing.assert_allclose(plain, team, rtol=1e-5)  # spread's slot rewards are the team reward
    shaped, _, shaping = run(0.5)
    np.testing.assert_allclose(shaped - plain, 0.5 * shaping, atol=1e-5)
    assert np.abs(shaped - plain).max() > 0


def test_train_runs_the_potential_mode_from_the_cli(tmp_path):
    argv = ["--algo", "ppo", "--env", "spread", "--reward", "potential", "-n", "2048", "--eval-freq", "0",
            "--final-eval-episodes", "0", "--verbose", "0", "-f", str(tmp_path), "-params", "n_steps:64", "edrd.shaping_coef:0.5"]
    train_main(argv)
    (run,) = (tmp_path / "ppo").iterdir()
    config = (run / "config.yml").read_text()
    assert "shaping_coef" in config and "potential" in config


def test_the_additive_form_pays_r_over_n_plus_a_bonus_that_fades_out_with_the_run(spread_demos):
    """``--reward uniform`` with a linearly fading bonus: R / n + eta_t zeta_i, eta_t = 0 after half the run."""
    venv, layout = make_vec_env("spread", n_envs=2, seed=0)
    wrapper = EDRDRewardWrapper(
        venv, spread_demos, layout=layout, mode="uniform", bonus_coef=0.5, bonus_decay="linear", bonus_until=0.5, seed=0
    )
    model = PPO("MlpPolicy", wrapper, n_steps=16, batch_size=96, n_epochs=1, seed=0, device="cpu")
    seen = []  # (progress at the rollout start, mean of r_i - R / n over the rollout)

    class Probe(EDRDCallback):
        def _on_rollout_start(self):
            super()._on_rollout_start()
            seen.append([1.0 - self.model._current_progress_remaining, []])

        def _on_step(self):
            team = np.array([info["team_reward"] for info in self.locals["infos"]])
            seen[-1][1].append(np.mean(self.locals["rewards"] - team / layout.n_agents))
            return True

    model.learn(96 * 4, callback=Probe(n_updates=1, batch_size=32))
    bonuses = [float(np.mean(b)) for _, b in seen]
    assert [progress for progress, _ in seen] == pytest.approx([0.0, 0.25, 0.5, 0.75])
    assert bonuses[0] > 0 and bonuses[1] > 0  # zeta_i > 0 while the weight is 0.5 and 0.25
    assert bonuses[2] == pytest.approx(0.0, abs=1e-6) and bonuses[3] == pytest.approx(0.0, abs=1e-6)
    assert wrapper.bonus_coef_now == 0.0


@pytest.mark.slow
def test_the_demonstrations_page_example_runs_as_written(tmp_path, monkeypatch, capsys):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    page = open(os.path.join(root, "docs", "demonstrations.md"), encoding="utf-8").read()
    (block,) = re.findall(r"```python\n(.*?)```", page, flags=re.S)
    assert block.strip() in open(os.path.join(root, "examples", "demonstrations.py"), encoding="utf-8").read()
    monkeypatch.chdir(tmp_path)
    runpy.run_path(os.path.join(root, "examples", "demonstrations.py"), run_name="__main__")
    learner, guide = map(int, re.findall(r"\d+", capsys.readouterr().out.splitlines()[-1]))
    assert guide > 0 and 20_000 <= learner + guide < 20_000 + 4 * 3 * 128 + 60 * 3 * 4
