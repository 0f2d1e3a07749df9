"""Registered environments follow the PettingZoo API and the registry gives helpful errors."""

import pytest
from pettingzoo.test import parallel_api_test

from edrd_sb3.envs import EnvSpec, get_env_spec, list_envs, make_parallel_env
from edrd_sb3.envs.registry import resolve_callable


@pytest.mark.parametrize("name", ["spread", "communication"])
def test_parallel_api(name):
    parallel_api_test(make_parallel_env(name), num_cycles=30)


@pytest.mark.parametrize("name", ["spread", "communication"])
def test_mpe_adapter_gives_pettingzoos_parallel_env_bit_for_bit(name):
    """MPEParallelEnv skips PettingZoo's per-agent cycle; it must not change a single number."""
    import numpy as np
    from mpe2 import simple_speaker_listener_v4, simple_spread_v4

    from edrd_sb3.envs import mpe

    kwargs = {**get_env_spec(name).default_kwargs, "max_cycles": 7}
    stock = {"spread": simple_spread_v4, "communication": simple_speaker_listener_v4}[name].parallel_env(**kwargs)
    fast = {"spread": mpe.make_spread, "communication": mpe.make_communication}[name](**kwargs)
    rng = np.random.default_rng(0)
    for episode in range(3):
        outputs = [env.reset(seed=episode) for env in (stock, fast)]
        while True:
            (stock_obs, *stock_rest), (fast_obs, *fast_rest) = outputs
            assert list(stock_obs) == list(fast_obs) and stock.agents == fast.agents
            assert all(np.array_equal(stock_obs[a], fast_obs[a]) and fast_obs[a].dtype == np.float32 for a in stock_obs)
            assert [dict(part) for part in stock_rest] == [dict(part) for part in fast_rest]  # rewards, ends, infos
            assert np.array_equal(stock.state(), fast.state())
            if not fast.agents:
                break
            actions = {a: int(rng.integers(stock.action_space(a).n)) for a in stock.agents}
            outputs = [env.step(actions) for env in (stock, fast)]
        assert len(outputs[1]) == 5 and all(outputs[1][3].values())  # each episode ends at its time limit
    with pytest.raises(ValueError, match="outside its action space"):
        fast.reset(seed=0)
        fast.step({a: 99 for a in fast.agents})
    with pytest.raises(RuntimeError, match="call reset"):
        for _ in range(8):
            fast.step({a: 0 for a in fast.possible_agents})


def test_spread_defaults_are_the_papers_task():
    env = make_parallel_env("spread")
    assert env.possible_agents == ["agent_0", "agent_1", "agent_2"]
    assert env.unwrapped.local_ratio == 0.0 and env.unwrapped.max_cycles == 25
    assert env.action_space("agent_0").n == 5


def test_env_kwargs_override_defaults_and_typos_are_caught():
    assert make_parallel_env("spread", {"N": 4}).possible_agents[-1] == "agent_3"
    with pytest.raises(TypeError, match="unexpected keyword argument 'n'.*check the spelling"):
        make_parallel_env("spread", {"n": 4})


def test_resolved_env_kwargs_layer_factory_defaults_spec_defaults_and_overrides(team_env_factory):
    from edrd_sb3.envs.registry import resolved_env_kwargs

    resolved = resolved_env_kwargs("spread", {"N": 4})
    assert resolved["N"] == 4 and resolved["local_ratio"] == 0.0 and resolved["max_cycles"] == 25
    assert resolved_env_kwargs("spread")["N"] == 3
    assert resolved_env_kwargs(lambda size=5, name="x", obj=object(): None, {"size": 7}) == {"size": 7, "name": "x"}
    assert resolved_env_kwargs(team_env_factory()) == {}  # an instance: nothing to resolve


def test_heterogeneous_env_is_padded_to_common_spaces():
    env = make_parallel_env("communication")
    assert env.observation_space("speaker_0") == env.observation_space("listener_0")
    assert env.action_space("speaker_0") == env.action_space("listener_0")


@pytest.mark.parametrize("continuous", [False, True])
def test_padding_gives_supersuits_padded_env_bit_for_bit(continuous):
    """PadSpaces pads in the ParallelEnv API; spaces and every number must be those of SuperSuit's padding."""
    import numpy as np
    import supersuit as ss

    from edrd_sb3.envs import mpe
    from edrd_sb3.envs.padding import PadSpaces

    kwargs = {**get_env_spec("communication").default_kwargs, "max_cycles": 6, "continuous_actions": continuous}
    stock = ss.pad_action_space_v0(ss.pad_observations_v0(mpe.make_communication(**kwargs)))
    fast = make_parallel_env(mpe.make_communication, kwargs)
    assert isinstance(fast, PadSpaces)
    for agent in stock.possible_agents:
        assert fast.observation_space(agent) == stock.observation_space(agent)
        assert fast.action_space(agent) == stock.action_space(agent)
    space = fast.action_space("speaker_0")
    rng = np.random.default_rng(0)
    for episode in range(2):
        outputs = [env.reset(seed=episode) for env in (stock, fast)]
        while True:
            (stock_obs, *stock_rest), (fast_obs, *fast_rest) = outputs
            assert set(stock_obs) == set(fast_obs)  # SuperSuit's AEC round trip reorders the keys; the VecEnv does not read them in order
            assert all(np.array_equal(stock_obs[a], fast_obs[a]) and stock_obs[a].dtype == fast_obs[a].dtype for a in stock_obs)
            assert [dict(part) for part in stock_rest] == [dict(part) for part in fast_rest]  # rewards, ends, infos
            if not fast.agents:
                break
            # discrete: actions up to the padded n (the speaker's extra ones mean 0); Box: entries beyond an agent's dropped
            actions = {a: rng.uniform(space.low, space.high).astype(space.dtype) if continuous else int(rng.integers(space.n))
                       for a in stock.agents}
            outputs = [env.step(actions) for env in (stock, fast)]


def test_unknown_name_lists_known_envs():
    with pytest.raises(KeyError) as info:
        get_env_spec("comunication")
    assert "Did you mean 'communication'" in str(info.value) and "spread" in str(info.value)
    assert {"spread", "communication"} <= set(list_envs())


def test_user_parallel_env_and_factory_are_accepted(team_env_factory):
    env = team_env_factory()
    assert make_parallel_env(env) is env
    assert make_parallel_env(team_env_factory, {"n_agents": 2}).possible_agents == ["agent_0", "agent_1"]
    with pytest.raises(TypeError, match="ParallelEnv"):
        make_parallel_env(lambda: object())


@pytest.mark.parametrize(
    "name, expert_class",
    [("spread", "SpreadExpert"), ("communication", "CommunicationExpert"), ("formation-32-0.05", "FormationExpert")],
)
def test_builtin_experts_are_import_paths_resolved_on_use(name, expert_class):
    spec = get_env_spec(name)
    assert isinstance(spec.expert, str)  # the env module does not import its expert
    env = make_parallel_env(name)
    expert = spec.make_expert(env)
    assert type(expert).__name__ == expert_class and type(expert) is resolve_callable(spec.expert)


def test_expert_factory_or_bad_reference(team_env_factory):
    env = team_env_factory()
    assert EnvSpec("t", team_env_factory, expert=lambda e: ("expert of", e)).make_expert(env) == ("expert of", env)
    with pytest.raises(ValueError, match="'t' has no built-in expert"):
        EnvSpec("t", team_env_factory).make_expert(env)
    with pytest.raises(ImportError, match="'edrd_sb3.no_such_module:X'.*no module named 'edrd_sb3.no_such_module'"):
        EnvSpec("t", team_env_factory, expert="edrd_sb3.no_such_module:X").make_expert(env)
    with pytest.raises(ImportError, match="'edrd_sb3.envs.mpe:NoSuchExpert'.*no attribute 'NoSuchExpert'"):
        resolve_callable("edrd_sb3.envs.mpe:NoSuchExpert")
    with pytest.raises(ValueError, match="'package.module:attribute'"):
        resolve_callable("edrd_sb3.envs.mpe.make_spread")
    with pytest.raises(TypeError, match="not a callable"):
        resolve_callable("edrd_sb3.envs.mpe:COVER_RADIUS")
    assert resolve_callable("edrd_sb3.envs.registry:EnvSpec.make_expert") is EnvSpec.make_expert
