"""Registry of named PettingZoo environments; importing this module registers the built-in ones."""

from edrd_sb3.envs import mpe  # noqa: F401  (registers spread, communication)
from edrd_sb3.envs import formation  # noqa: F401  (registers formation-<size>-<density>)
from edrd_sb3.envs.registry import (
    EnvSpec,
    get_env_spec,
    list_envs,
    make_parallel_env,
    register_env,
)

__all__ = ["EnvSpec", "get_env_spec", "list_envs", "make_parallel_env", "register_env"]
