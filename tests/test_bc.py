"""Warm start: behaviour cloning learns the expert's actions; the value warm-up leaves the policy alone."""

from types import SimpleNamespace

import numpy as np
import pytest
import torch as th
from sb3_contrib import RecurrentPPO
from stable_baselines3 import PPO

from edrd_sb3 import EDRDRewardWrapper, make_vec_env
from edrd_sb3.sb3.behavior_cloning import CriticWarmupCallback, behavior_clone, split_by_episode
from edrd_sb3.sb3.internals import critic_modules


def parameters(model, critic: bool):
    ids = {id(p) for module in critic_modules(model.policy) for p in module.parameters()}
    return [p.detach().clone() for p in model.policy.parameters() if (id(p) in ids) == critic]


def changed(before, model, critic: bool) -> bool:
    return any(not th.equal(a, b) for a, b in zip(before, parameters(model, critic)))


@pytest.fixture
def spread_venv(spread_demos):
    venv, layout = make_vec_env("spread", n_envs=2, seed=0, env_kwargs={"max_cycles": 5})
    yield EDRDRewardWrapper(venv, spread_demos, layout=layout, mode="team")
    venv.close()


@pytest.fixture(scope="module")
def spread_demos():
    from edrd_sb3 import collect_demonstrations

    return collect_demonstrations("spread", 300, seed=0, progress=False)


def test_cloning_learns_the_expert_actions(spread_venv, spread_demos):
    model = PPO("MlpPolicy", spread_venv, n_steps=16, batch_size=32, seed=0, device="cpu")
    result = behavior_clone(model, spread_demos, epochs=30, seed=0)
    assert result.val_accuracy > result.val_accuracy_before + 0.1 and result.val_accuracy > 0.3


@pytest.mark.parametrize("seed", range(6))
def test_a_few_episodes_keep_their_pairs_for_the_cloning(seed):
    """64 collected steps on formation are one expert episode and a 2-step tail: whichever the seed,
    the cloning trains on the episode; two full episodes hold none out rather than half."""
    episode_and_tail = SimpleNamespace(episode=np.repeat([0, 1], [62, 2]))
    split = split_by_episode(episode_and_tail, val_fraction=0.1, seed=seed)
    assert split["train"].sum() == 62 and split["val"].sum() == 2
    two_episodes = SimpleNamespace(episode=np.repeat([0, 1], [30, 30]))
    assert split_by_episode(two_episodes, val_fraction=0.1, seed=seed)["train"].all()
    many = SimpleNamespace(episode=np.repeat(np.arange(20), 5))
    assert split_by_episode(many, val_fraction=0.1, seed=seed)["val"].sum() == 10


@pytest.mark.parametrize("algo", [PPO, RecurrentPPO])
def test_value_warmup_trains_only_the_critic_until_its_budget(spread_venv, algo):
    policy = "MlpLstmPolicy" if algo is RecurrentPPO else "MlpPolicy"
    model = algo(policy, spread_venv, n_steps=8, batch_size=24, n_epochs=2, seed=0, device="cpu")
    rollout = 8 * spread_venv.num_envs
    actor, critic = parameters(model, critic=False), parameters(model, critic=True)
    warmup = CriticWarmupCallback(warmup_steps=2 * rollout)
    model.learn(2 * rollout, callback=warmup)
    assert changed(critic, model, critic=True) and not changed(actor, model, critic=False)
    assert all(p.requires_grad for p in model.policy.parameters())  # released when training stops
    model.learn(2 * rollout, callback=warmup, reset_num_timesteps=False)  # past the budget: everything trains
    assert changed(actor, model, critic=False)


def test_value_warmup_needs_an_actor_critic():
    with pytest.raises(TypeError, match="no value network"):
        critic_modules(th.nn.Linear(2, 2))
    with pytest.raises(ValueError, match=">= 0"):
        CriticWarmupCallback(-1)
