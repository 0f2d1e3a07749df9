"""EDRD for Stable-Baselines3: expert demonstrations guide the decomposition of a team reward."""

from edrd_sb3.sb3.callbacks import EDRDCallback
from edrd_sb3.data.recorder import collect_demonstrations
from edrd_sb3.data.demonstrations import Demonstrations, DemonstrationError, load_demonstrations, save_demonstrations
from edrd_sb3.core.discriminator import Discriminator
from edrd_sb3.envs import get_env_spec, list_envs, make_parallel_env, register_env
from edrd_sb3.core.layout import TeamLayout
from edrd_sb3.sb3.vec_env import PettingZooVecEnv, TeamVecMonitor, make_vec_env
from edrd_sb3.version import __version__
from edrd_sb3.sb3.reward_wrapper import EDRDRewardWrapper

__all__ = [
    "DemonstrationError",
    "Demonstrations",
    "Discriminator",
    "EDRDCallback",
    "EDRDRewardWrapper",
    "PettingZooVecEnv",
    "TeamLayout",
    "TeamVecMonitor",
    "__version__",
    "collect_demonstrations",
    "get_env_spec",
    "list_envs",
    "load_demonstrations",
    "make_parallel_env",
    "make_vec_env",
    "register_env",
    "save_demonstrations",
]
