"""Registered environments follow the PettingZoo API and the registry gives helpful errors."""

import pytest
from pettingzoo.test import parallel_api_test

from edrd_sb3.envs import EnvSpec, get_env_spec, list_envs, make_parallel_env
from edrd_sb3.envs.registry import resolve_callable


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
