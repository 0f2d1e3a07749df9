"""MAPPO: the central-state observation, the centralised-critic policies, mappo / rmappo through the CLIs."""

import io
import os
import re
import runpy

import numpy as np
import pytest
import torch as th
import yaml
from sb3_contrib import RecurrentPPO
from stable_baselines3 import PPO

from edrd_sb3 import (
    CentralStateVecEnv, EDRDRewardWrapper, SharedPolicyTeam, collect_demonstrations, evaluate, load_demonstrations,
    make_parallel_env, make_vec_env, save_demonstrations, train,
)
from edrd_sb3.sb3.behavior_cloning import behavior_clone
from edrd_sb3.sb3.central_critic import CentralCriticPolicy, RecurrentCentralCriticPolicy
from edrd_sb3.sb3.central_state import CentralStateBox, pad_local_obs
from edrd_sb3.sb3.internals import in_process_parallel_envs
from edrd_sb3.sb3.policies import detect_algo, load_model
from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.zoo.runs import RunPaths

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPREAD = dict(max_cycles=5)  # short episodes: terminal steps within a few steps
TINY = ["-params", "n_envs:2", "n_steps:16", "batch_size:96", "n_epochs:1", "edrd.n_updates:1", "edrd.batch_size:32"]
ROLLOUT = 2 * 3 * 16


def central_env(state_info=True, n_envs=2, env_kwargs=SPREAD, vec_backend="batched"):
    venv, layout = make_vec_env(
        "spread", n_envs=n_envs, seed=0, env_kwargs=env_kwargs, state_info=state_info, vec_backend=vec_backend
    )
    return CentralStateVecEnv(EDRDRewardWrapper(venv, layout=layout, mode="team")), venv


@pytest.fixture(scope="module")
def tiny_demos(tmp_path_factory):
    """Six spread episodes: enough that the BC warm start holds one out and reports its accuracy."""
    path = tmp_path_factory.mktemp("demos") / "spread.npz"
    return save_demonstrations(str(path), collect_demonstrations("spread", 150, seed=0, progress=False))


@pytest.mark.parametrize("vec_backend", ["batched", "supersuit"])
@pytest.mark.parametrize("state_info", [True, False])
def test_observation_is_local_obs_state_and_agent_index_also_at_terminal_steps(state_info, vec_backend):
    venv, base = central_env(state_info, vec_backend=vec_backend)
    space = venv.observation_space
    assert isinstance(space, CentralStateBox) and venv.state_from_env is state_info
    assert (space.local_dim, space.state_dim, space.n_agents, space.shape) == (18, 54, 3, (75,))
    obs = venv.reset()
    inner = base.venv.venv
    # the true state: each SuperSuit copy's state(), or the batched env's states of all copies
    true_states = (lambda: inner.state()) if vec_backend == "batched" else (lambda: [c.state() for c in in_process_parallel_envs(inner)])

    for step in range(6):
        local = obs[:, :18]
        states = true_states()
        for team in range(2):
            state = obs[3 * team : 3 * team + 3, 18:72]
            assert np.allclose(state, state[0])  # one state per team
            truth = states[team] if state_info else local[3 * team : 3 * team + 3].reshape(-1)
            assert np.allclose(state[0], truth, atol=1e-6)
        assert np.array_equal(obs[:, 72:], np.tile(np.eye(3), (2, 1)))
        obs, _, dones, infos = venv.step(np.zeros(6, dtype=np.int64))
        assert not any("state" in info or "reset_state" in info for info in infos)
        if dones.any():  # max_cycles=5: step 5 ends every team; the terminal obs carries the terminal state
            assert step == 4
            terminal = np.stack([infos[slot]["terminal_observation"] for slot in range(6)])
            assert terminal.shape == (6, 75) and not np.allclose(terminal[:, :18], obs[:, :18])
            for team in range(2):
                assert np.allclose(terminal[3 * team, 18:72], terminal[3 * team : 3 * team + 3, :18].reshape(-1), atol=1e-6)


@pytest.mark.parametrize("algo, policy", [(PPO, CentralCriticPolicy), (RecurrentPPO, RecurrentCentralCriticPolicy)])
def test_the_critic_sees_the_state_and_the_actor_does_not(algo, policy):
    venv, _ = central_env(n_envs=1)
    model = algo(policy, venv, n_steps=8, batch_size=24, n_epochs=1, seed=0, device="cpu", policy_kwargs=dict(net_arch=[16]))
    obs = venv.reset()
    perturbed = obs.copy()
    perturbed[:, 18:] += np.random.default_rng(0).normal(size=perturbed[:, 18:].shape) * 3.0
    pol = model.policy
    args = ()
    if algo is RecurrentPPO:
        zeros = th.zeros(1, 3, pol.lstm_hidden_state_shape[2])
        args = ((zeros, zeros), th.ones(3))
    with th.no_grad():
        probs = [pol.get_distribution(th.as_tensor(o), *args) for o in (obs, perturbed)]
        probs = [(p[0] if isinstance(p, tuple) else p).distribution.probs for p in probs]
        values = [pol.predict_values(th.as_tensor(o), *args) for o in (obs, perturbed)]
        local = obs.copy()
        local[:, :18] += 1.0
        moved = pol.get_distribution(th.as_tensor(local), *args)
        moved = (moved[0] if isinstance(moved, tuple) else moved).distribution.probs
    assert th.allclose(probs[0], probs[1])
    assert not th.allclose(values[0], values[1])
    assert not th.allclose(probs[0], moved)  # the actor does read its own observation
    assert isinstance(venv.observation_space, CentralStateBox)


@pytest.mark.parametrize("algo, policy", [(PPO, CentralCriticPolicy), (RecurrentPPO, RecurrentCentralCriticPolicy)])
def test_ppo_and_recurrent_ppo_learn_with_the_central_critic_and_save_and_load(tmp_path, algo, policy):
    venv, _ = central_env(n_envs=2)
    model = algo(policy, venv, n_steps=8, batch_size=24, n_epochs=2, seed=0, device="cpu",
                 policy_kwargs=dict(net_arch=[16], **({"lstm_hidden_size": 16} if algo is RecurrentPPO else {})))
    critic = [p.detach().clone() for p in model.policy.mlp_extractor.value_net.parameters()]
    actor = [p.detach().clone() for p in model.policy.mlp_extractor.policy_net.parameters()]
    model.learn(96)
    assert model.num_timesteps == 96
    assert any(not th.equal(a, b) for a, b in zip(critic, model.policy.mlp_extractor.value_net.parameters()))
    assert any(not th.equal(a, b) for a, b in zip(actor, model.policy.mlp_extractor.policy_net.parameters()))
    path = str(tmp_path / "model.zip")
    model.save(path)
    assert detect_algo(path) is algo
    loaded = load_model(path, device="cpu")
    assert type(loaded.policy) is policy and loaded.observation_space == model.observation_space
    obs = venv.reset()
    state = None if algo is PPO else (np.zeros((1, 6, 16), np.float32),) * 2
    kwargs = {} if algo is PPO else dict(state=state, episode_start=np.ones(6))
    assert np.array_equal(model.predict(obs, deterministic=True, **kwargs)[0], loaded.predict(obs, deterministic=True, **kwargs)[0])
    # acting from local observations only: padded with zeros (the actor reads the local part)
    expert = SharedPolicyTeam(loaded, env=make_parallel_env("spread", SPREAD))
    par_env = make_parallel_env("spread", SPREAD)
    observations, _ = par_env.reset(seed=0)
    expert.reset(par_env, observations)
    actions = expert.act(observations)
    local = np.stack([observations[a] for a in par_env.possible_agents])
    if algo is PPO:
        direct = loaded.predict(pad_local_obs(local, loaded.observation_space), deterministic=True)[0]
        assert [actions[a] for a in par_env.possible_agents] == direct.tolist()


def test_behaviour_cloning_of_a_central_critic_model_from_local_demonstrations():
    from stable_baselines3.common.vec_env import VecNormalize

    demos = collect_demonstrations("spread", 400, seed=0, progress=False)
    accuracy = {}
    for name, policy in (("ippo", "MlpPolicy"), ("mappo", CentralCriticPolicy)):
        venv, layout = make_vec_env("spread", n_envs=1, seed=0)
        venv = EDRDRewardWrapper(venv, layout=layout, mode="team")
        norm = VecNormalize(CentralStateVecEnv(venv) if name == "mappo" else venv)
        model = PPO(policy, norm, seed=0, device="cpu")
        result = behavior_clone(model, demos, 30, vec_normalize=norm, seed=0)
        accuracy[name] = (result.val_accuracy_before, result.val_accuracy)
    local = demos.obs.reshape(-1, 18)
    assert np.allclose(norm.obs_rms.mean[:18], local.mean(axis=0), atol=1e-3)  # seeded with the demos' local obs
    assert np.allclose(norm.obs_rms.mean[18:], 0.0) and np.allclose(norm.obs_rms.var[18:], 1.0)  # the rest kept
    before, after = accuracy["mappo"]
    assert after > before + 0.1 and after > accuracy["ippo"][1] - 0.05, accuracy  # clones as well as IPPO


def test_mappo_zoo_files_and_policy_names():
    for env in ("spread", "communication", "formation-32-0.05", "formation-128-0.15"):
        for algo in ("mappo", "rmappo"):
            params, ippo = hp.load_hyperparams(algo, env), hp.load_hyperparams("ppo", env)
            assert params["central_state"] is True and hp.policy(algo, params).__name__ == params["policy"]
            # the same demonstrations and budget; formation's rollout is the paper's 1.5 x map size for every
            # learner (spread's PPO entry has Optuna's n_steps)
            assert (params["n_demos"], params["n_timesteps"] if algo == "mappo" else 0) == (
                ippo["n_demos"], ippo["n_timesteps"] if algo == "mappo" else 0
            )
            assert env == "spread" or params["n_steps"] == ippo["n_steps"]
    rmappo = hp.load_hyperparams("rmappo", "spread")
    assert rmappo["clip_range_vf"] == 0.2 and rmappo["policy_kwargs"]["net_arch"] == [64, 64]
    assert rmappo["policy_kwargs"]["lstm_hidden_size"] == 64 and rmappo["policy_kwargs"]["n_lstm_layers"] == 1
    assert hp.load_hyperparams("ppo", "spread")["central_state"] is False  # the default, for every other zoo file
    assert hp.policy("ppo", hp.load_hyperparams("ppo", "spread")) == "MlpPolicy"
    with pytest.raises(hp.HyperparameterError, match="central_state: true"):
        hp.load_hyperparams("ppo", "spread", overrides={"central_state": True})
    with pytest.raises(hp.HyperparameterError, match="central_state: false"):
        hp.load_hyperparams("mappo", "spread", overrides={"central_state": False})
    with pytest.raises(hp.HyperparameterError, match="Unknown policy 'os.system'"):
        hp.load_hyperparams("ppo", "spread", overrides={"policy": "os.system"})
    with pytest.raises(hp.HyperparameterError, match="Unknown policy 'RecurrentCentralCriticPolicy' for PPO"):
        hp.load_hyperparams("mappo", "spread", overrides={"policy": "RecurrentCentralCriticPolicy"})


@pytest.mark.slow
def test_mappo_uses_the_ippo_demos_and_trains_evaluates_and_resumes_through_the_clis(tmp_path, tiny_demos):
    common = ["--env", "spread", "-n", str(2 * ROLLOUT), "-f", str(tmp_path), "--demos", tiny_demos, "--verbose", "0",
              "--eval-freq", str(ROLLOUT), "--eval-episodes", "1", "--bc-epochs", "1", *TINY]
    ippo = train.main(["--algo", "ppo", *common, "--final-eval-episodes", "0"])
    mappo = train.main(["--algo", "mappo", *common, "--final-eval-episodes", "1"])
    assert mappo["run_folder"] == os.path.join(str(tmp_path), "mappo", "spread_1")
    assert np.isfinite(mappo["final_mean_team_return"]) and 0.0 <= mappo["bc_val_accuracy"] <= 1.0
    paths = RunPaths(mappo["run_folder"], "spread")
    same = [load_demonstrations(RunPaths(s["run_folder"], "spread").demonstrations) for s in (ippo, mappo)]
    assert np.array_equal(same[0].obs, same[1].obs) and same[1].obs.shape[2:] == (18,)  # one demos.npz, local obs
    config = yaml.safe_load(open(paths.config))
    assert config["central_state"] is True and config["policy"] == "CentralCriticPolicy"
    model = load_model(paths.final_model, device="cpu")
    assert detect_algo(paths.final_model) is PPO and isinstance(model.policy, CentralCriticPolicy)
    assert isinstance(model.observation_space, CentralStateBox)
    results = evaluate.main(["--algo", "mappo", "--env", "spread", "-f", str(tmp_path), "-n", "2"], out=io.StringIO())
    assert results["team_return"].shape == (2,) and np.isfinite(results["team_return"]).all()
    resumed = train.main(["-i", paths.root, "-n", str(4 * ROLLOUT), "--verbose", "0", "--final-eval-episodes", "0",
                          "--eval-freq", "0"])
    assert resumed["run_folder"] == os.path.join(str(tmp_path), "mappo", "spread_2")
    assert resumed["num_timesteps"] == 4 * ROLLOUT and resumed["interrupted"] is None
    again = load_model(RunPaths(resumed["run_folder"], "spread").final_model, device="cpu")
    assert isinstance(again.policy, CentralCriticPolicy)


def test_the_mappo_example_of_the_usage_docs_runs(tmp_path, monkeypatch):
    text = open(os.path.join(ROOT, "docs", "usage.md"), encoding="utf-8").read()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", text, flags=re.S) if "CentralCriticPolicy" in b]
    assert len(blocks) == 1, "docs/usage.md should have one MAPPO example"
    monkeypatch.chdir(tmp_path)
    namespace = runpy.run_path(str(_write(tmp_path / "mappo.py", blocks[0])), run_name="__main__")
    assert isinstance(namespace["model"].policy, CentralCriticPolicy) and namespace["model"].num_timesteps >= 2000


def _write(path, text):
    path.write_text(text)
    return path


def test_the_state_reaches_the_vec_env_from_subprocess_copies_too():
    local, _ = central_env(n_envs=2)
    venv, layout = make_vec_env("spread", n_envs=2, seed=0, env_kwargs=SPREAD, num_cpus=2, state_info=True)
    remote = CentralStateVecEnv(EDRDRewardWrapper(venv, layout=layout, mode="team"))
    try:
        assert remote.state_from_env and len(venv.venv.reset_infos) == 6  # one reset info per slot (slot_infos)
        np.testing.assert_allclose(remote.reset(), local.reset(), atol=1e-6)
        for _ in range(5):
            actions = np.zeros(6, dtype=np.int64)
            (obs_r, _, done_r, info_r), (obs_l, _, _, info_l) = remote.step(actions), local.step(actions)
            np.testing.assert_allclose(obs_r, obs_l, atol=1e-6)
        assert done_r.all()
        np.testing.assert_allclose(info_r[4]["terminal_observation"], info_l[4]["terminal_observation"], atol=1e-6)
    finally:
        remote.close()
