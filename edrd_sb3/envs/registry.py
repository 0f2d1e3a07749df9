"""Named environments with their defaults, their built-in expert and their evaluation metrics."""

import difflib
import importlib
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Union

from pettingzoo.utils.env import ParallelEnv

EnvFactory = Callable[..., ParallelEnv]
# An expert factory takes the (padded) ParallelEnv it will act in and returns an ``Expert``.
ExpertFactory = Callable[[ParallelEnv], Any]
# A factory, or the import path ``"package.module:attribute"`` of one (resolved on first use, so an
# env module never imports its expert's, higher-layer, module).
ExpertRef = Union[str, ExpertFactory]
# Metrics read off the env at the end of an episode (e.g. landmarks covered), for evaluation.
MetricsFn = Callable[[ParallelEnv], Dict[str, float]]
EnvLike = Union[str, ParallelEnv, EnvFactory]


@dataclass
class EnvSpec:
    """
    A registered environment.

    :param name: registry name, e.g. ``"spread"``
    :param factory: builds the PettingZoo ``ParallelEnv`` from keyword arguments
    :param default_kwargs: keyword arguments used unless the user overrides them
    :param expert: the built-in expert used by ``python -m edrd_sb3.collect``: a factory taking the
        env, or its import path ``"package.module:attribute"`` (see :func:`resolve_callable`)
    :param episode_metrics: metrics read off the env after the last step of an episode
    :param description: one line shown in listings and error messages
    """

    name: str
    factory: EnvFactory
    default_kwargs: Dict[str, Any] = field(default_factory=dict)
    expert: Optional[ExpertRef] = None
    episode_metrics: Optional[MetricsFn] = None
    description: str = ""

    def make(self, **overrides: Any) -> ParallelEnv:
        kwargs = {**self.default_kwargs, **overrides}
        try:
            return self.factory(**kwargs)
        except TypeError as e:
            if "argument" not in str(e):
                raise
            raise TypeError(
                f"Bad env kwargs for {self.name!r} ({e}). Its defaults are {self.default_kwargs}; "
                "check the spelling of --env-kwargs."
            ) from e

    def make_expert(self, env: ParallelEnv) -> Any:
        """
        The built-in expert for ``env``.

        :param env: the (padded) ParallelEnv the expert will act in
        :return: an :class:`~edrd_sb3.experts.base.Expert`
        """
        if self.expert is None:
            raise ValueError(f"The env {self.name!r} has no built-in expert.")
        factory = resolve_callable(self.expert) if isinstance(self.expert, str) else self.expert
        return factory(env)


def resolve_callable(ref: str) -> Callable[..., Any]:
    """
    The callable named by an import path (imported, never evaluated).

    :param ref: ``"package.module:attribute"``, e.g. ``"edrd_sb3.experts.mpe_controllers:SpreadExpert"``
    :return: the attribute (dotted attributes are followed)
    :raises ImportError: naming ``ref`` when its module or attribute is missing
    :raises ValueError: when ``ref`` is not of the form ``"package.module:attribute"``
    :raises TypeError: when the attribute is not callable
    """
    module_name, sep, attribute = ref.partition(":")
    if not sep or not module_name or not attribute:
        raise ValueError(f"Bad import path {ref!r}: expected 'package.module:attribute'.")
    try:
        target: Any = importlib.import_module(module_name)
    except ModuleNotFoundError as e:
        raise ImportError(f"Cannot resolve {ref!r}: no module named {e.name!r}.") from e
    for name in attribute.split("."):
        try:
            target = getattr(target, name)
        except AttributeError:
            raise ImportError(f"Cannot resolve {ref!r}: module {module_name!r} has no attribute {attribute!r}.") from None
    if not callable(target):
        raise TypeError(f"Cannot resolve {ref!r}: {attribute!r} is a {type(target).__name__}, not a callable.")
    return target


_REGISTRY: Dict[str, EnvSpec] = {}


def register_env(spec: EnvSpec, overwrite: bool = False) -> EnvSpec:
    """Add ``spec`` to the registry (``overwrite=True`` to replace an existing name)."""
    if spec.name in _REGISTRY and not overwrite:
        raise ValueError(f"An env named {spec.name!r} is already registered; pass overwrite=True to replace it.")
    _REGISTRY[spec.name] = spec
    return spec


def list_envs() -> List[str]:
    """Names of all registered environments."""
    return sorted(_REGISTRY)


def get_env_spec(name: str) -> EnvSpec:
    """The spec registered as ``name``; an unknown name raises with the known names and the closest."""
    try:
        return _REGISTRY[name]
    except KeyError:
        close = difflib.get_close_matches(name, list_envs(), n=1)
        hint = f" Did you mean {close[0]!r}?" if close else ""
        raise KeyError(f"Unknown env {name!r}.{hint} Known envs: {', '.join(list_envs())}.") from None


def make_parallel_env(env: EnvLike, env_kwargs: Optional[Dict[str, Any]] = None) -> ParallelEnv:
    """
    Build a PettingZoo ``ParallelEnv`` from a registry name, a factory or an env instance,
    padded (SuperSuit ``pad_observations_v0`` / ``pad_action_space_v0``) when agents' spaces differ,
    so that every agent can be served by one shared policy.
    """
    env_kwargs = dict(env_kwargs or {})
    if isinstance(env, str):
        par_env = get_env_spec(env).make(**env_kwargs)
    elif isinstance(env, ParallelEnv):
        if env_kwargs:
            raise ValueError("env_kwargs can only be used with a registry name or a factory, not an env instance.")
        par_env = env
    elif callable(env):
        par_env = env(**env_kwargs)
    else:
        raise TypeError(f"Expected an env name, a PettingZoo ParallelEnv or a factory, got {type(env).__name__}.")
    if not isinstance(par_env, ParallelEnv):
        raise TypeError(
            f"Expected a PettingZoo ParallelEnv, got {type(par_env).__name__}. For an AEC env use "
            "pettingzoo.utils.conversions.aec_to_parallel(env)."
        )
    return pad_if_heterogeneous(par_env)


def pad_if_heterogeneous(par_env: ParallelEnv) -> ParallelEnv:
    """Pad observations and actions to common spaces when the agents' spaces differ."""
    import supersuit as ss

    agents = par_env.possible_agents
    if any(par_env.observation_space(a) != par_env.observation_space(agents[0]) for a in agents):
        par_env = ss.pad_observations_v0(par_env)
    if any(par_env.action_space(a) != par_env.action_space(agents[0]) for a in agents):
        par_env = ss.pad_action_space_v0(par_env)
    return par_env


def env_spec_or_none(env: EnvLike) -> Optional[EnvSpec]:
    """The registry spec when ``env`` is a registered name, else ``None``."""
    return get_env_spec(env) if isinstance(env, str) else None
