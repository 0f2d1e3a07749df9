"""The interface every expert implements: act for all agents of one PettingZoo ParallelEnv."""

from abc import ABC, abstractmethod
from typing import Any, Dict, Optional

from pettingzoo.utils.env import ParallelEnv

Observations = Dict[str, Any]
Actions = Dict[str, Any]


class Expert(ABC):
    """
    A demonstrator for one PettingZoo ``ParallelEnv``.

    ``collect`` calls :meth:`reset` after every ``env.reset`` and :meth:`act` before every
    ``env.step``. Observations and actions are those of the env as given (padded when the agents
    are heterogeneous), so the recorded demonstrations match what the SB3 VecEnv sees.
    Experts that plan (e.g. a MAPF solver) may read the env's state in :meth:`reset`.
    """

    def reset(self, env: ParallelEnv, observations: Observations, seed: Optional[int] = None) -> None:
        """Start a new episode (``observations`` are those returned by ``env.reset``)."""

    @abstractmethod
    def act(self, observations: Observations) -> Actions:
        """One action per agent present in ``observations``."""
