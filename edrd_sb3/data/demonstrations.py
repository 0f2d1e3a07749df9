"""Expert demonstrations: one joint step of all agents per row, stored as a pickle-free ``.npz``.

Arrays: ``obs`` ``[N, n_agents, *obs_shape]``, ``actions`` ``[N, n_agents, *act_shape]``,
``episode`` ``[N]``; plus ``meta``, a JSON string (format version, env id and kwargs, agent names
and types, space descriptions, expert kind, per-episode returns, the filter used, package version).
Envs with an action mask in the observation (:mod:`edrd_sb3.envs.action_mask`) keep ``obs``
without it and the masks in the optional ``action_masks`` ``[N, n_agents, n_actions]`` (for
behaviour cloning; the discriminator never sees them). Envs whose agents die keep which agents
were alive in the optional ``active`` ``[N, n_agents]``: a dead agent's (zero or "stop-only")
pair is the env's, not the expert's, so :meth:`Demonstrations.pairs_of_agents` leaves it out by default
(behaviour cloning); the discriminator's expert side asks for it (``include_dead=True``; where it goes is
``EDRDRewardModel.from_demonstrations``' ``dead_expert_pairs``): leaving it out cost MAPPO + EDRD on SMAX 3m 50
points of win rate on two seeds (docs/results.md).
"""

import json
import os
import zipfile
import zlib
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

import numpy as np
from gymnasium import spaces

from edrd_sb3.core.atomic import atomic_path
from edrd_sb3.envs.action_mask import unmasked_space
from edrd_sb3.version import __version__

FORMAT_VERSION = 1
REQUIRED_ARRAYS = ("obs", "actions", "episode", "meta")
OPTIONAL_ARRAYS = ("action_masks", "active")


class DemonstrationError(ValueError):
    """Demonstrations that do not fit the environment (or are malformed)."""


def describe_space(space: spaces.Space) -> Dict[str, Any]:
    """A JSON-friendly description of a gymnasium space, used to check demos against an env."""
    if isinstance(space, spaces.Discrete):
        return {"type": "Discrete", "n": int(space.n), "start": int(space.start)}
    if isinstance(space, spaces.MultiDiscrete):
        return {"type": "MultiDiscrete", "nvec": space.nvec.tolist()}
    if isinstance(space, spaces.Box):
        return {"type": "Box", "shape": list(space.shape), "dtype": str(space.dtype)}
    raise DemonstrationError(
        f"Unsupported space {space}: demonstrations support Box observations and Discrete, MultiDiscrete or Box actions."
    )


@dataclass
class Demonstrations:
    """
    Expert demonstrations of a team.

    :param obs: observations, ``[N, n_agents, *obs_shape]``
    :param actions: actions, ``[N, n_agents, *act_shape]`` (integers for discrete spaces)
    :param episode: index of the episode each row comes from, ``[N]``
    :param meta: everything else (see module docstring)
    :param action_masks: legal actions when the observations carried a mask, ``[N, n_agents, n_actions]``
    :param active: which agents were alive, ``[N, n_agents]`` bool (``None``: all of them)
    """

    obs: np.ndarray
    actions: np.ndarray
    episode: np.ndarray
    meta: Dict[str, Any] = field(default_factory=dict)
    action_masks: Optional[np.ndarray] = None
    active: Optional[np.ndarray] = None

    def __post_init__(self) -> None:
        check_arrays(self.obs, self.actions, self.episode)
        if self.action_masks is not None and self.action_masks.shape[:2] != self.obs.shape[:2]:
            raise DemonstrationError(
                f"Malformed demonstrations: `action_masks` has shape {self.action_masks.shape}, obs {self.obs.shape}."
            )
        if self.active is not None:
            if self.active.shape != self.obs.shape[:2]:
                raise DemonstrationError(
                    f"Malformed demonstrations: `active` has shape {self.active.shape}, it must be {self.obs.shape[:2]} "
                    "(one flag per row and agent); re-collect them with python -m edrd_sb3.collect."
                )
            self.active = self.active.astype(bool)

    def __len__(self) -> int:
        return len(self.obs)

    @property
    def n_agents(self) -> int:
        return self.obs.shape[1]

    def pairs_of_agents(
        self, agent_indices: Optional[Sequence[int]] = None, rows: Optional[np.ndarray] = None, include_dead: bool = False
    ) -> Dict[str, np.ndarray]:
        """
        (obs, action) pairs of the given agents in the given rows, flattened over rows, then agents;
        the pairs of agents that were dead (``active``) are left out unless ``include_dead``.

        :param agent_indices: the agents to keep (default: all)
        :param rows: boolean mask or indices of the rows (joint steps) to keep (default: all)
        :param include_dead: keep the dead agents' pairs too
        :return: ``"obs"`` ``[n_pairs, *obs_shape]`` and ``"actions"`` ``[n_pairs, *act_shape]`` (and
            ``"action_masks"`` when the demos have them), ``n_pairs = n_rows * n_agents`` minus the dead (unless ``include_dead``)
        """
        arrays = {"obs": self.obs, "actions": self.actions}
        if self.action_masks is not None:
            arrays["action_masks"] = self.action_masks
        alive = np.ones(self.obs.shape[:2], dtype=bool) if self.active is None or include_dead else self.active
        pairs = {}
        for key, array in {**arrays, "alive": alive}.items():
            if rows is not None:
                array = array[rows]
            if agent_indices is not None:
                array = array[:, agent_indices]
            pairs[key] = array.reshape(-1, *array.shape[2:])
        alive = pairs.pop("alive")
        return {key: array[alive] for key, array in pairs.items()}


def check_arrays(obs: np.ndarray, actions: np.ndarray, episode: np.ndarray) -> None:
    """Internal consistency: matching lengths, at least 2-d arrays, finite values."""
    problems = []
    if obs.ndim < 3:
        problems.append(f"`obs` must be [N, n_agents, *obs_shape], got shape {obs.shape}")
    if actions.ndim < 2:
        problems.append(f"`actions` must be [N, n_agents, *act_shape], got shape {actions.shape}")
    if episode.ndim != 1:
        problems.append(f"`episode` must be [N], got shape {episode.shape}")
    if not problems:
        if not (len(obs) == len(actions) == len(episode)):
            problems.append(f"lengths differ: obs {len(obs)}, actions {len(actions)}, episode {len(episode)}")
        if obs.shape[1] != actions.shape[1]:
            problems.append(f"obs has {obs.shape[1]} agents but actions has {actions.shape[1]}")
        if len(obs) == 0:
            problems.append("there are no demonstrations (N = 0)")
    if not problems:
        for name, arr in (("obs", obs), ("actions", actions)):
            if np.issubdtype(arr.dtype, np.floating) and not np.isfinite(arr).all():
                bad = int((~np.isfinite(arr)).reshape(len(arr), -1).any(axis=1).sum())
                problems.append(f"`{name}` has NaN or inf values in {bad} rows; drop those rows or re-collect")
    if problems:
        raise DemonstrationError("Malformed demonstrations: " + "; ".join(problems) + ".")


def validate_demonstrations(
    demos: Demonstrations,
    observation_space: spaces.Space,
    action_space: spaces.Space,
    n_agents: Optional[int] = None,
    agent_names: Optional[List[str]] = None,
) -> None:
    """Check the demos against an env's (per-agent) spaces and agent count; list every mismatch
    (the observations without the env's action mask, see :mod:`edrd_sb3.envs.action_mask`)."""
    observation_space = unmasked_space(observation_space)
    problems = []
    if n_agents is not None and demos.n_agents != n_agents:
        problems.append(f"the demos have {demos.n_agents} agents per step, the env has {n_agents}")
    saved_names = demos.meta.get("agent_names")
    if agent_names is not None and saved_names is not None and list(saved_names) != list(agent_names):
        problems.append(f"agent names differ: demos {saved_names}, env {list(agent_names)}")
    if not isinstance(observation_space, spaces.Box):
        problems.append(f"observation space {observation_space} is not a Box (flatten it first)")
    elif tuple(demos.obs.shape[2:]) != tuple(observation_space.shape):
        problems.append(f"observation shape: demos {tuple(demos.obs.shape[2:])}, env {observation_space.shape}")
    elif not np.can_cast(demos.obs.dtype, np.float64):
        problems.append(f"observation dtype {demos.obs.dtype} is not numeric")
    problems += _action_problems(demos.actions, action_space)
    if problems:
        raise DemonstrationError(
            "The demonstrations do not match the environment: " + "; ".join(problems) + ". "
            "Collect demonstrations on this env (python -m edrd_sb3.collect --env ...) or use matching env kwargs."
        )


def _action_problems(actions: np.ndarray, action_space: spaces.Space) -> List[str]:
    act_shape = tuple(actions.shape[2:])
    if isinstance(action_space, spaces.Discrete):
        if act_shape != ():
            return [f"action shape: demos {act_shape}, env Discrete needs () per agent"]
        if not np.issubdtype(actions.dtype, np.integer):
            return [f"discrete actions must be integers, got dtype {actions.dtype}"]
        low, high = action_space.start, action_space.start + action_space.n - 1
        if actions.min() < low or actions.max() > high:
            return [f"actions range over [{actions.min()}, {actions.max()}], env allows [{low}, {high}]"]
        return []
    if isinstance(action_space, spaces.MultiDiscrete):
        if act_shape != tuple(action_space.shape):
            return [f"action shape: demos {act_shape}, env {action_space.shape}"]
        if not np.issubdtype(actions.dtype, np.integer):
            return [f"discrete actions must be integers, got dtype {actions.dtype}"]
        if (actions < 0).any() or (actions >= action_space.nvec).any():
            return [f"actions out of range for {action_space}"]
        return []
    if isinstance(action_space, spaces.Box):
        if act_shape != tuple(action_space.shape):
            return [f"action shape: demos {act_shape}, env {action_space.shape}"]
        return []
    return [f"unsupported action space {action_space}"]


def save_demonstrations(path: str, demos: Demonstrations) -> str:
    """Write ``demos`` to ``path`` (``.npz``) atomically: a crash never leaves a half-written file."""
    path = os.fspath(path)
    if not path.endswith(".npz"):
        path += ".npz"
    meta = {"format_version": FORMAT_VERSION, "package_version": __version__, **demos.meta}
    optional = {key: getattr(demos, key) for key in OPTIONAL_ARRAYS if getattr(demos, key) is not None}
    with atomic_path(path, suffix=".npz") as tmp:
        np.savez_compressed(
            tmp, obs=demos.obs, actions=demos.actions, episode=demos.episode, meta=np.array(json.dumps(meta)), **optional
        )
    return path


def load_demonstrations(path: str, env: Any = None) -> Demonstrations:
    """
    Load demonstrations saved by :func:`save_demonstrations` (never unpickles).

    :param env: optional env to check them against: an SB3 VecEnv built by
        :func:`edrd_sb3.make_vec_env`, a PettingZoo ParallelEnv or a registry name.
    """
    if not os.path.exists(path):
        raise FileNotFoundError(
            f"No demonstrations at {path!r}. Create them with: python -m edrd_sb3.collect --env <name> -o {path}"
        )
    redo = f"re-create it with python -m edrd_sb3.collect --env <name> -o {path}"
    if os.path.isdir(path):
        raise DemonstrationError(f"{path!r} is a folder, not a demonstrations .npz file; pass the file itself.")
    try:
        with np.load(path, allow_pickle=False) as data:
            missing = [k for k in REQUIRED_ARRAYS if k not in data.files]
            if missing:
                raise DemonstrationError(f"{path!r} lacks the arrays {missing}; it was not written by save_demonstrations.")
            arrays = {k: data[k] for k in REQUIRED_ARRAYS + OPTIONAL_ARRAYS if k in data.files}
    except DemonstrationError:
        raise
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, zlib.error) as e:
        reason = " ".join(str(e).split()) or type(e).__name__
        raise DemonstrationError(f"{path!r} is not a demonstrations file readable without pickle ({reason}); {redo}.") from e
    try:
        meta = json.loads(str(arrays["meta"]))
    except json.JSONDecodeError as e:
        raise DemonstrationError(f"{path!r} has a `meta` entry that is not JSON ({e}); {redo}.") from e
    if not isinstance(meta, dict):
        raise DemonstrationError(f"{path!r} has a `meta` entry that is not a JSON object; {redo}.")
    if meta.get("format_version", 0) > FORMAT_VERSION:
        raise DemonstrationError(
            f"{path!r} uses format version {meta['format_version']}; this edrd_sb3 reads up to {FORMAT_VERSION}. Upgrade edrd_sb3."
        )
    demos = Demonstrations(
        arrays["obs"], arrays["actions"], arrays["episode"], meta, arrays.get("action_masks"), arrays.get("active")
    )
    if env is not None:
        validate_against_env(demos, env)
    return demos


def _innermost_layout(venv: Any) -> Any:
    """The ``layout`` of the innermost env of ``venv``'s chain of ``.venv`` wrappers that has one, or ``None``
    (duck-typed: the layout :func:`edrd_sb3.make_vec_env` gave its VecEnv, not one a wrapper made up)."""
    layout = None
    while venv is not None:
        layout = getattr(venv, "layout", layout)
        venv = getattr(venv, "venv", None)
    return layout


def validate_against_env(demos: Demonstrations, env: Any) -> None:
    """
    Check ``demos`` against an env and list every mismatch.

    :param env: a registry name, a PettingZoo ParallelEnv, or a vectorised env: anything with
        ``observation_space`` and ``action_space`` (per agent), e.g. an SB3 VecEnv; when its chain of
        ``.venv`` wrappers holds a ``layout`` (a :class:`~edrd_sb3.core.layout.TeamLayout`, as
        :func:`edrd_sb3.make_vec_env` builds), the agent count and names are checked too
    :raises DemonstrationError: when the demos do not fit
    """
    from pettingzoo.utils.env import ParallelEnv

    from edrd_sb3.envs.registry import make_parallel_env

    if isinstance(env, str):
        env = make_parallel_env(env)
    if isinstance(env, ParallelEnv):
        first = env.possible_agents[0]
        validate_demonstrations(
            demos, env.observation_space(first), env.action_space(first), len(env.possible_agents), env.possible_agents
        )
        return
    layout = _innermost_layout(env)
    validate_demonstrations(
        demos,
        env.observation_space,
        env.action_space,
        None if layout is None else layout.n_agents,
        None if layout is None else list(layout.agent_names),
    )
