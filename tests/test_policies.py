"""The one algorithm registry, model-zip reader and VecNormalize freezer."""

import zipfile

import pytest
from stable_baselines3 import A2C, PPO
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3 import make_vec_env
from edrd_sb3.sb3 import policies
from edrd_sb3.zoo import hyperparams as hp


def test_every_spelling_of_an_algorithm_has_one_canonical_name():
    from sb3_contrib import RecurrentPPO

    for name in ("recurrent_ppo", "ppo_lstm", "RecurrentPPO", "recurrent-ppo", "PPO_LSTM"):
        assert policies.canonical_algo(name) == "recurrent_ppo"
    assert policies.algo_class("PPO") is PPO and policies.algo_class("a2c") is A2C
    assert policies.algo_class("ppo_lstm") is RecurrentPPO
    with pytest.raises(ValueError, match=r"Unknown algo 'dqn'; choose one of \['ppo', 'recurrent_ppo', 'a2c', 'mappo', 'rmappo', 'ppo_lstm'\]"):
        policies.canonical_algo("dqn")
    with pytest.raises(hp.HyperparameterError, match="choose one of"):
        hp.algo_class("dqn")


def test_model_zip_data_and_timesteps(tmp_path):
    venv, _ = make_vec_env("spread", n_envs=1, seed=0)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=24, n_epochs=1, device="cpu")
    model.learn(24)
    path = str(tmp_path / "ppo.zip")
    model.save(path)
    assert policies.saved_timesteps(path) == model.num_timesteps
    assert policies.read_model_data(path[: -len(".zip")])["n_steps"] == 8  # the suffix may be left out
    assert policies.detect_algo(path) is PPO
    assert isinstance(policies.load_model(path, device="cpu"), PPO)
    with zipfile.ZipFile(tmp_path / "empty.zip", "w"):
        pass
    with pytest.raises(ValueError, match="not a model saved by Stable-Baselines3"):
        policies.read_model_data(str(tmp_path / "empty.zip"))
    with pytest.raises(FileNotFoundError):
        policies.saved_timesteps(str(tmp_path / "missing.zip"))


def test_frozen_vecnormalize_leaves_the_original_alone(tmp_path):
    venv, _ = make_vec_env("spread", n_envs=1, seed=0)
    vecnormalize = VecNormalize(venv)
    vecnormalize.reset()
    frozen = policies.frozen_vecnormalize(vecnormalize)
    assert not frozen.training and not frozen.norm_reward and frozen.venv is None
    assert vecnormalize.training and vecnormalize.norm_reward and frozen.obs_rms is not vecnormalize.obs_rms
    vecnormalize.save(str(tmp_path / "vecnormalize.pkl"))
    loaded = policies.load_vecnormalize(str(tmp_path / "vecnormalize.pkl"))
    assert not loaded.training and not loaded.norm_reward
    assert loaded.obs_rms.count == pytest.approx(vecnormalize.obs_rms.count)
