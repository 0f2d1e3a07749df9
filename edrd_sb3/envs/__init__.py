"""Registry of named PettingZoo environments; importing this module registers the built-in ones."""

from edrd_sb3.envs import mpe  # noqa: F401  (registers spread, communication)
from edrd_sb3.envs import formation  # noqa: F401  (registers formation-<size>-<density>)
from edrd_sb3.envs import smax  # noqa: F401  (registers smax-<map>; JaxMARL is imported only when one is built)
from edrd_sb3.envs.registry import (
    EnvSpec,
    UnknownEnvError,
    env_folder_name,
    get_env_spec,
    import_env_modules,
    list_envs,
    make_parallel_env,
    register_env,
)

__all__ = [
    "EnvSpec",
    "UnknownEnvError",
    "env_folder_name",
    "get_env_spec",
    "import_env_modules",
    "list_envs",
    "make_parallel_env",
    "register_env",
]
