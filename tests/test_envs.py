"""Registered environments follow the PettingZoo API and the registry gives helpful errors."""

import pytest
from pettingzoo.test import parallel_api_test

from edrd_sb3.envs import get_env_spec, list_envs, make_parallel_env


@pytest.mark.parametrize("name", ["spread", "communication"])
def test_parallel_api(name):
    parallel_api_test(make_parallel_env(name), num_cycles=30)


def test_spread_defaults_are_the_papers_task():
    env = make_parallel_env("spread")
    assert env.possible_agents == ["agent_0", "agent_1", "agent_2"]
    assert env.unwrapped.local_ratio == 0.0 and env.unwrapped.max_cycles == 25
    assert env.action_space("agent_0").n == 5


def test_env_kwargs_override_defaults_and_typos_are_caught():
    assert make_parallel_env("spread", {"N": 4}).possible_agents[-1] == "agent_3"
    with pytest.raises(TypeError, match="unexpected keyword argument 'n'.*check the spelling"):
        make_parallel_env("spread", {"n": 4})


def test_heterogeneous_env_is_padded_to_common_spaces():
    env = make_parallel_env("communication")
    assert env.observation_space("speaker_0") == env.observation_space("listener_0")
    assert env.action_space("speaker_0") == env.action_space("listener_0")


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
