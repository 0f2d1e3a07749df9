"""Which vec-env slot belongs to which team, agent and agent type.

SuperSuit flattens ``n_copies`` PettingZoo envs of ``n_agents`` agents into one VecEnv with
``slot = copy_index * n_agents + agent_index`` (agents in ``possible_agents`` order).
:class:`TeamLayout` is the single source of truth for that grouping.
"""

from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import numpy as np


def default_agent_type(agent_name: str) -> str:
    """PettingZoo naming convention: ``"listener_0"`` -> ``"listener"``."""
    prefix, sep, suffix = agent_name.rpartition("_")
    return prefix if sep and suffix.isdigit() else agent_name


@dataclass(frozen=True)
class TeamLayout:
    """
    Slot layout of a SuperSuit-built VecEnv.

    :param agent_names: names of the agents of one team, in ``possible_agents`` order
    :param num_envs: total number of VecEnv slots (``n_copies * n_agents``)
    :param agent_types: type of each agent of one team (agents of one type share a discriminator).
        Default: the agent name without its ``_<index>`` suffix.
    """

    agent_names: Tuple[str, ...]
    num_envs: int
    agent_types: Tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        object.__setattr__(self, "agent_names", tuple(self.agent_names))
        if len(self.agent_names) == 0:
            raise ValueError("A TeamLayout needs at least one agent name.")
        if not self.agent_types:
            object.__setattr__(self, "agent_types", tuple(default_agent_type(n) for n in self.agent_names))
        object.__setattr__(self, "agent_types", tuple(self.agent_types))
        if len(self.agent_types) != len(self.agent_names):
            raise ValueError(
                f"Got {len(self.agent_types)} agent types for {len(self.agent_names)} agents; "
                "pass one type per agent of a team."
            )
        if self.num_envs <= 0 or self.num_envs % self.n_agents != 0:
            raise ValueError(
                f"The VecEnv has {self.num_envs} slots, which is not a multiple of n_agents={self.n_agents}. "
                "SuperSuit lays out one slot per agent per env copy: check n_agents, or build the VecEnv "
                "with edrd_sb3.make_vec_env."
            )

    @property
    def n_agents(self) -> int:
        return len(self.agent_names)

    @property
    def n_teams(self) -> int:
        return self.num_envs // self.n_agents

    @property
    def type_names(self) -> List[str]:
        """Distinct agent types, in order of first appearance."""
        return list(dict.fromkeys(self.agent_types))

    @property
    def agent_type_ids(self) -> np.ndarray:
        """Type index of each agent of one team, shape ``(n_agents,)``."""
        names = self.type_names
        return np.array([names.index(t) for t in self.agent_types], dtype=np.int64)

    @property
    def slot_type_ids(self) -> np.ndarray:
        """Type index of every slot, shape ``(num_envs,)``."""
        return np.tile(self.agent_type_ids, self.n_teams)

    @property
    def slot_team(self) -> np.ndarray:
        """Team (env copy) index of every slot."""
        return np.repeat(np.arange(self.n_teams), self.n_agents)

    def describe(self) -> str:
        """One line per agent type: its agents and their slots (``slot = copy * n_agents + agent``)."""
        lines = [
            f"TeamLayout: {self.n_teams} copies x {self.n_agents} agents = {self.num_envs} slots "
            f"(slot = copy * {self.n_agents} + agent), {len(self.type_names)} agent type(s), one discriminator each"
        ]
        for type_id, name in enumerate(self.type_names):
            agents = np.flatnonzero(self.agent_type_ids == type_id)
            slots = np.flatnonzero(self.slot_type_ids == type_id)
            shown = ", ".join(str(s) for s in slots[:8]) + (", ..." if len(slots) > 8 else "")
            members = ", ".join(f"{self.agent_names[a]} (agent {a})" for a in agents)
            lines.append(f"  type {name!r}: {members}; slots {shown}")
        return "\n".join(lines)

    def to_teams(self, per_slot: np.ndarray) -> np.ndarray:
        """Reshape ``(num_envs, ...)`` into ``(n_teams, n_agents, ...)``."""
        return per_slot.reshape(self.n_teams, self.n_agents, *per_slot.shape[1:])


def make_layout(
    num_envs: int,
    n_agents: Optional[int] = None,
    agent_names: Optional[Sequence[str]] = None,
    agent_types: Optional[Sequence[str]] = None,
) -> TeamLayout:
    """Build a layout from whatever the user knows: agent names, or just their number."""
    if agent_names is None:
        if n_agents is None:
            raise ValueError("Pass either `layout`, `agent_names` or `n_agents` so slots can be grouped into teams.")
        if agent_types is not None and len(agent_types) != n_agents:
            raise ValueError(f"Got {len(agent_types)} agent types for n_agents={n_agents}.")
        agent_names = [f"agent_{i}" for i in range(n_agents)]
        agent_types = agent_types or ["agent"] * n_agents
    elif n_agents is not None and n_agents != len(agent_names):
        raise ValueError(f"n_agents={n_agents} does not match the {len(agent_names)} agent names given.")
    return TeamLayout(tuple(agent_names), num_envs, tuple(agent_types or ()))
