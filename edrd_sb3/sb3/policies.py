"""The algorithms a team policy is trained with, and how a saved one is read back.

One registry of algorithms (:data:`ALGORITHMS`) and of the policies edrd_sb3 adds to them
(:data:`POLICIES`), one reader of the ``data`` JSON of a model zip, one model loader and one way to
freeze ``VecNormalize`` statistics for acting.
"""

import copy
import importlib
import json
import os
import pickle
import re
import zipfile
from typing import Any, Dict, Optional, Type, Union

import numpy as np
from gymnasium import spaces
from pettingzoo.utils.env import ParallelEnv
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3.sb3.central_state import local_observation_space

AlgoLike = Union[str, Type[BaseAlgorithm]]
PathLike = Union[str, "os.PathLike[str]"]

# Canonical name -> "module:class" (imported on first use: sb3-contrib only when asked for).
# mappo / rmappo are PPO / RecurrentPPO with a centralised critic: their zoo files set the policy
# (POLICIES) and `central_state: true` (the CentralStateVecEnv observation).
ALGORITHMS: Dict[str, str] = {
    "ppo": "stable_baselines3:PPO",
    "recurrent_ppo": "sb3_contrib:RecurrentPPO",
    "a2c": "stable_baselines3:A2C",
    "mappo": "stable_baselines3:PPO",
    "rmappo": "sb3_contrib:RecurrentPPO",
}
ALIASES: Dict[str, str] = {"ppo_lstm": "recurrent_ppo"}
# Policies by the name a zoo file or -params gives (an allow-list: nothing else is imported).
# All of them mask illegal actions when the observation declares a mask (sb3/action_mask.py).
POLICIES: Dict[str, str] = {
    "CentralCriticPolicy": "edrd_sb3.sb3.central_critic:CentralCriticPolicy",
    "RecurrentCentralCriticPolicy": "edrd_sb3.sb3.central_critic:RecurrentCentralCriticPolicy",
    "MaskedMlpPolicy": "edrd_sb3.sb3.action_mask:MaskedActorCriticPolicy",
    "MaskedMlpLstmPolicy": "edrd_sb3.sb3.action_mask:MaskedRecurrentActorCriticPolicy",
}
RECURRENT_POLICIES = ("RecurrentCentralCriticPolicy", "MaskedMlpLstmPolicy")
CENTRAL_CRITIC_POLICIES = ("CentralCriticPolicy", "RecurrentCentralCriticPolicy")


def _squash(name: str) -> str:
    return name.lower().replace("_", "").replace("-", "")


def canonical_algo(name: str) -> str:
    """
    The canonical name of an algorithm: ``"PPO"`` -> ``"ppo"``, ``"ppo_lstm"`` and ``"RecurrentPPO"``
    -> ``"recurrent_ppo"`` (case, ``_`` and ``-`` do not matter).

    :param name: an algorithm name or alias
    :raises ValueError: for an unknown name, listing the valid ones
    """
    known = {_squash(key): key for key in ALGORITHMS}
    known.update({_squash(alias): target for alias, target in ALIASES.items()})
    canonical = known.get(_squash(name)) if isinstance(name, str) else None
    if canonical is None:
        raise ValueError(f"Unknown algo {name!r}; choose one of {list(ALGORITHMS) + list(ALIASES)}.")
    return canonical


def is_recurrent_algo(name: str) -> bool:
    """Whether the algorithm is RecurrentPPO (``recurrent_ppo``, ``rmappo``)."""
    return ALGORITHMS[canonical_algo(name)] == "sb3_contrib:RecurrentPPO"


def algo_class(name: str) -> Type[BaseAlgorithm]:
    """
    The SB3 / sb3-contrib class of an algorithm.

    :param name: an algorithm name or alias (see :func:`canonical_algo`)
    """
    module_name, _, class_name = ALGORITHMS[canonical_algo(name)].partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:  # pragma: no cover - sb3-contrib is a dependency
        package = module_name.replace("_", "-")
        raise ImportError(f"{class_name} needs {package}: pip install {package}") from err
    return getattr(module, class_name)


def _import(target: str) -> Any:
    module_name, _, class_name = target.partition(":")
    return getattr(importlib.import_module(module_name), class_name)


def policy_class(name: str, algo: str) -> Union[str, Type[BasePolicy]]:
    """
    The policy to build ``algo`` with: a stock alias of the algorithm (``"MlpPolicy"``,
    ``"MlpLstmPolicy"``, ...) as it is, a name of :data:`POLICIES` as its class.

    :param name: the ``policy`` of a zoo entry
    :param algo: an algorithm name or alias (see :func:`canonical_algo`)
    :raises ValueError: for an unknown name or one the algorithm cannot use, listing the valid ones
    """
    cls = algo_class(algo)
    aliases = dict(getattr(cls, "policy_aliases", {}))
    if name in aliases:
        return name
    recurrent_algo = "MlpLstmPolicy" in aliases
    usable = [key for key in POLICIES if (key in RECURRENT_POLICIES) == recurrent_algo]
    if name not in usable:
        raise ValueError(f"Unknown policy {name!r} for {cls.__name__}; choose one of {list(aliases) + usable}.")
    return _import(POLICIES[name])


def is_central_critic(policy: Union[str, type, None]) -> bool:
    """Whether ``policy`` (a name or a class) is one of the centralised-critic policies of :data:`POLICIES`."""
    name = policy if isinstance(policy, str) else getattr(policy, "__name__", None)
    return name in CENTRAL_CRITIC_POLICIES


def _resolve_path(path: PathLike) -> str:
    path = os.fspath(path)
    if os.path.isfile(path):
        return path
    if os.path.isfile(path + ".zip"):
        return path + ".zip"
    raise FileNotFoundError(f"No saved SB3 model at {path!r} (nor {path + '.zip'!r}).")


def read_model_data(path: PathLike) -> Dict[str, Any]:
    """
    The ``data`` JSON of a model zip written by ``model.save`` (nothing is unpickled).

    :param path: the ``.zip`` (the suffix may be left out)
    :raises ValueError: when the file is not a model saved by SB3
    """
    path = _resolve_path(path)
    try:
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
    except (zipfile.BadZipFile, KeyError, json.JSONDecodeError) as err:
        raise ValueError(f"{path!r} is not a model saved by Stable-Baselines3 ({err}).") from err
    if not isinstance(data, dict):
        raise ValueError(f"{path!r} is not a model saved by Stable-Baselines3 (its data is not a mapping).")
    return data


def saved_timesteps(path: PathLike) -> int:
    """``num_timesteps`` stored in a model zip (see :func:`read_model_data`)."""
    data = read_model_data(path)
    try:
        return int(data["num_timesteps"])
    except (KeyError, TypeError, ValueError) as err:
        raise ValueError(f"{os.fspath(path)!r} is not a model zip saved by Stable-Baselines3 ({err!r}).") from err


def detect_algo(path: PathLike) -> Type[BaseAlgorithm]:
    """
    The algorithm class (``PPO``, ``A2C`` or ``RecurrentPPO``) that saved the model at ``path``,
    read from its ``data`` JSON: a recurrent policy class means ``RecurrentPPO``, a ``clip_range``
    means ``PPO``, ``n_steps`` without ``n_epochs`` means ``A2C``.

    :param path: the ``.zip`` written by ``model.save`` (the suffix may be left out)
    """
    data = read_model_data(path)
    policy_module = str(data.get("policy_class", {}).get("__module__", ""))
    init = re.match(r"<function (\w+)\.__init__", str(data.get("policy_class", {}).get("__init__", "")))
    recurrent_inits = {"RecurrentActorCriticPolicy"} | {POLICIES[name].partition(":")[2] for name in RECURRENT_POLICIES}
    if "recurrent" in policy_module or (init is not None and init.group(1) in recurrent_inits):
        return algo_class("recurrent_ppo")
    if "clip_range" in data:
        return algo_class("ppo")
    if "n_steps" in data and "policy_class" in data and "n_epochs" not in data:
        return algo_class("a2c")
    raise ValueError(
        f"Cannot tell which algorithm saved {os.fspath(path)!r} (policy module {policy_module!r}); "
        "pass algo= (e.g. algo='ppo' or the class itself)."
    )


def load_model(path: PathLike, algo: Optional[AlgoLike] = None, device: str = "auto") -> BaseAlgorithm:
    """
    Load a saved SB3 model.

    :param path: the ``.zip`` written by ``model.save`` (the suffix may be left out)
    :param algo: the algorithm class or its name (see :func:`canonical_algo`); detected from the
        zip when ``None``
    :param device: torch device of the policy
    """
    path = _resolve_path(path)
    if algo is None:
        cls = detect_algo(path)
    elif isinstance(algo, str):
        cls = algo_class(algo)
    elif isinstance(algo, type) and issubclass(algo, BaseAlgorithm):
        cls = algo
    else:
        raise TypeError(f"algo must be a name or a BaseAlgorithm subclass, got {algo!r}.")
    return cls.load(path, device=device)


def _freeze(vecnormalize: VecNormalize) -> VecNormalize:
    vecnormalize.training = False
    vecnormalize.norm_reward = False
    return vecnormalize


def frozen_vecnormalize(vecnormalize: VecNormalize) -> VecNormalize:
    """
    A copy of ``vecnormalize``'s observation statistics for acting, leaving the original (e.g. the
    training env's) untouched: ``training=False``, no reward normalisation, no inner env.
    """
    return _freeze(copy.deepcopy(vecnormalize))  # VecNormalize pickles without its venv: stats only


def load_vecnormalize(path: PathLike) -> VecNormalize:
    """
    The statistics saved by ``VecNormalize.save`` (a pickle: load only trusted files), frozen like
    :func:`frozen_vecnormalize`.

    :param path: the ``vecnormalize.pkl``
    """
    with open(os.fspath(path), "rb") as file:
        vecnormalize = pickle.load(file)
    if not isinstance(vecnormalize, VecNormalize):
        raise TypeError(f"{path!r} holds a {type(vecnormalize).__name__}, not a pickled VecNormalize.")
    return _freeze(vecnormalize)


def _same_space(a: spaces.Space, b: spaces.Space) -> bool:
    """Whether a policy for ``a`` can act in ``b``: same kind and shape (bounds may differ)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, spaces.Discrete):
        return a.n == b.n and a.start == b.start
    if isinstance(a, spaces.MultiDiscrete):
        return np.array_equal(a.nvec, b.nvec)
    if isinstance(a, (spaces.Box, spaces.MultiBinary)):
        return a.shape == b.shape
    return a == b


def check_team_spaces(model: BaseAlgorithm, env: ParallelEnv) -> None:
    """
    Check that every agent of ``env`` has the model's observation and action spaces.

    :param model: the SB3 model (a centralised-critic model acts on the local part of its observation)
    :param env: the PettingZoo ParallelEnv (padded when its agents differ)
    """
    for agent in env.possible_agents:
        for kind, model_space, env_space in (
            ("observation", local_observation_space(model.observation_space), env.observation_space(agent)),
            ("action", model.action_space, env.action_space(agent)),
        ):
            if not _same_space(model_space, env_space):
                raise ValueError(
                    f"The model's {kind} space is {model_space} but agent {agent!r} of the env has {env_space}. "
                    "Use the env the model was trained on (built with edrd_sb3.envs.make_parallel_env, "
                    "which pads heterogeneous agents)."
                )
