"""An expert that replays a saved Stable-Baselines3 policy for every agent of a parameter-shared team."""

import json
import os
import pickle
import zipfile
from typing import Dict, List, Optional, Tuple, Type, Union

import numpy as np
from gymnasium import spaces
from pettingzoo.utils.env import ParallelEnv
from stable_baselines3 import A2C, PPO
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3.experts.base import Actions, Expert, Observations
from edrd_sb3.sb3.internals import is_recurrent, lstm_state_shape

AlgoLike = Union[str, Type[BaseAlgorithm]]
PathLike = Union[str, "os.PathLike[str]"]


def _recurrent_ppo() -> Type[BaseAlgorithm]:
    try:
        from sb3_contrib import RecurrentPPO
    except ImportError as err:  # pragma: no cover - sb3-contrib is a dependency
        raise ImportError("Loading a RecurrentPPO model needs sb3-contrib: pip install sb3-contrib") from err
    return RecurrentPPO


def _algo_classes() -> Dict[str, Type[BaseAlgorithm]]:
    return {"ppo": PPO, "a2c": A2C, "recurrentppo": _recurrent_ppo()}


def _resolve_path(path: PathLike) -> str:
    path = os.fspath(path)
    if os.path.isfile(path):
        return path
    if os.path.isfile(path + ".zip"):
        return path + ".zip"
    raise FileNotFoundError(f"No saved SB3 model at {path!r} (nor {path + '.zip'!r}).")


def detect_algo(path: PathLike) -> Type[BaseAlgorithm]:
    """
    The algorithm class (``PPO``, ``A2C`` or ``RecurrentPPO``) that saved the model at ``path``,
    read from the zip's ``data`` JSON without unpickling anything: a recurrent policy class means
    ``RecurrentPPO``, a ``clip_range`` means ``PPO``, otherwise ``A2C``.

    :param path: path to the ``.zip`` written by ``model.save``
    :return: the algorithm class
    """
    path = _resolve_path(path)
    try:
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
    except (zipfile.BadZipFile, KeyError, json.JSONDecodeError) as err:
        raise ValueError(f"{path!r} is not a model saved by Stable-Baselines3 ({err}).") from err
    policy_module = str(data.get("policy_class", {}).get("__module__", ""))
    if "recurrent" in policy_module:
        return _recurrent_ppo()
    if "clip_range" in data:
        return PPO
    if "n_steps" in data and "policy_class" in data and "n_epochs" not in data:
        return A2C
    raise ValueError(
        f"Cannot tell which algorithm saved {path!r} (policy module {policy_module!r}); "
        "pass algo= (e.g. algo='ppo' or the class itself)."
    )


def load_sb3_model(path: PathLike, algo: Optional[AlgoLike] = None, device: str = "auto") -> BaseAlgorithm:
    """
    Load a saved SB3 model.

    :param path: path to the ``.zip`` written by ``model.save`` (the suffix may be left out)
    :param algo: the algorithm class or its name (``"ppo"``, ``"a2c"``, ``"recurrentppo"``);
        detected from the zip when ``None``
    :param device: torch device for the policy
    :return: the loaded model
    """
    path = _resolve_path(path)
    if algo is None:
        algo_class = detect_algo(path)
    elif isinstance(algo, str):
        classes = _algo_classes()
        key = algo.lower().replace("_", "").replace("-", "")
        if key not in classes:
            raise ValueError(f"Unknown algo {algo!r}; use one of {sorted(classes)} or pass the class itself.")
        algo_class = classes[key]
    elif isinstance(algo, type) and issubclass(algo, BaseAlgorithm):
        algo_class = algo
    else:
        raise TypeError(f"algo must be a name or a BaseAlgorithm subclass, got {algo!r}.")
    return algo_class.load(path, device=device)


def load_vecnormalize(path: PathLike) -> VecNormalize:
    """
    The observation statistics saved by ``VecNormalize.save`` (a pickle: load only trusted files),
    frozen (``training=False``) and without reward normalisation.

    :param path: path to the ``vecnormalize.pkl``
    """
    with open(os.fspath(path), "rb") as file:
        vec_normalize = pickle.load(file)
    if not isinstance(vec_normalize, VecNormalize):
        raise TypeError(f"{path!r} holds a {type(vec_normalize).__name__}, not a pickled VecNormalize.")
    vec_normalize.training = False
    vec_normalize.norm_reward = False
    return vec_normalize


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

    :param model: the SB3 model
    :param env: the PettingZoo ParallelEnv (padded when its agents differ)
    """
    for agent in env.possible_agents:
        for kind, model_space, env_space in (
            ("observation", model.observation_space, env.observation_space(agent)),
            ("action", model.action_space, env.action_space(agent)),
        ):
            if not _same_space(model_space, env_space):
                raise ValueError(
                    f"The model's {kind} space is {model_space} but agent {agent!r} of the env has {env_space}. "
                    "Use the env the model was trained on (built with edrd_sb3.envs.make_parallel_env, "
                    "which pads heterogeneous agents)."
                )


class SB3PolicyExpert(Expert):
    """
    A saved SB3 policy acting for every agent of a parameter-shared team: the agents' observations
    are stacked in ``possible_agents`` order into one batch for ``model.predict`` and the actions
    split back per agent. Recurrent policies (sb3-contrib ``RecurrentPPO``) keep one LSTM state per
    agent, cleared at every :meth:`reset`.

    :param model_or_path: a loaded SB3 model or the path of its saved ``.zip``
    :param deterministic: take the policy's most likely action instead of sampling
    :param algo: with a path, the algorithm class or name (``"ppo"``, ``"a2c"``, ``"recurrentppo"``);
        detected from the zip when ``None``
    :param vecnormalize: path of a ``vecnormalize.pkl`` (or a ``VecNormalize``) whose observation
        statistics were used in training; observations are normalised with it, frozen
    :param env: the env to act in, to check the spaces now rather than at the first :meth:`reset`
    :param device: torch device when loading from a path
    """

    def __init__(
        self,
        model_or_path: Union[BaseAlgorithm, PathLike],
        deterministic: bool = True,
        algo: Optional[AlgoLike] = None,
        vecnormalize: Optional[Union[VecNormalize, PathLike]] = None,
        env: Optional[ParallelEnv] = None,
        device: str = "auto",
    ) -> None:
        if isinstance(model_or_path, BaseAlgorithm):
            if algo is not None:
                raise ValueError("algo= is only used when loading from a path; got a model instance.")
            self.model = model_or_path
        elif isinstance(model_or_path, (str, os.PathLike)):
            self.model = load_sb3_model(model_or_path, algo=algo, device=device)
        else:
            raise TypeError(f"Expected an SB3 model or a path to its .zip, got {type(model_or_path).__name__}.")
        self.deterministic = deterministic
        if vecnormalize is None or isinstance(vecnormalize, VecNormalize):
            self.vecnormalize = vecnormalize
        else:
            self.vecnormalize = load_vecnormalize(vecnormalize)
        if self.vecnormalize is not None:
            # Only normalize_obs is used, which never updates the statistics: a VecNormalize passed
            # in (e.g. the training env's) is left exactly as it was.
            obs_shape = self.model.observation_space.shape
            stats_shape = getattr(self.vecnormalize.obs_rms, "mean", np.zeros(obs_shape)).shape
            if self.vecnormalize.norm_obs and stats_shape != obs_shape:
                raise ValueError(
                    f"The VecNormalize statistics have shape {stats_shape} but the model observes {obs_shape}."
                )
        self.recurrent = is_recurrent(self.model.policy)
        self.agents: Optional[List[str]] = None
        self._states: Dict[str, Tuple[np.ndarray, np.ndarray]] = {}
        self._episode_start: Dict[str, bool] = {}
        self._checked_env: Optional[int] = None
        if env is not None:
            self._bind(env)

    def _bind(self, env: ParallelEnv) -> None:
        if self._checked_env != id(env):
            check_team_spaces(self.model, env)
            self._checked_env = id(env)
        self.agents = list(env.possible_agents)

    def reset(self, env: ParallelEnv, observations: Observations, seed: Optional[int] = None) -> None:
        self._bind(env)
        self._reset_states()

    def _reset_states(self) -> None:
        """Zero LSTM states and a fresh episode start for every agent (recurrent policies only)."""
        if self.recurrent and self.agents is not None:
            zeros = np.zeros(lstm_state_shape(self.model.policy), dtype=np.float32)
            self._states = {agent: (zeros.copy(), zeros.copy()) for agent in self.agents}
            self._episode_start = {agent: True for agent in self.agents}

    def act(self, observations: Observations) -> Actions:
        if self.agents is None:
            raise RuntimeError("Call reset(env, observations) after env.reset() before act().")
        unknown = set(observations) - set(self.agents)
        if unknown:
            raise KeyError(f"Unknown agents {sorted(unknown)}; the env's agents are {self.agents}.")
        present = [agent for agent in self.agents if agent in observations]
        if not present:
            return {}
        obs = np.stack([np.asarray(observations[agent]) for agent in present])
        if self.vecnormalize is not None:
            obs = self.vecnormalize.normalize_obs(obs)
        if self.recurrent:
            if not self._states:
                self._reset_states()
            state = tuple(np.concatenate([self._states[a][i] for a in present], axis=1) for i in range(2))
            episode_start = np.array([self._episode_start[a] for a in present])
            actions, new_state = self.model.predict(
                obs, state=state, episode_start=episode_start, deterministic=self.deterministic
            )
            for j, agent in enumerate(present):
                self._states[agent] = (new_state[0][:, j : j + 1], new_state[1][:, j : j + 1])
                self._episode_start[agent] = False
        else:
            actions, _ = self.model.predict(obs, deterministic=self.deterministic)
        discrete = isinstance(self.model.action_space, spaces.Discrete)
        return {agent: int(actions[j]) if discrete else actions[j] for j, agent in enumerate(present)}
