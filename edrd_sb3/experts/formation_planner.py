"""The ECBS demonstrator of the formation grid world (the paper's grid-world expert, §5.1)."""

from typing import Dict, Optional

from pettingzoo.utils.env import ParallelEnv

from edrd_sb3.experts.base import Actions, Expert, Observations
from edrd_sb3.envs.grid import MOVES
from edrd_sb3.experts.ecbs import PlanResult, plan_paths

_ACTION_OF_MOVE = {move: action for action, move in enumerate(MOVES)}


class FormationExpert(Expert):
    """
    Plans the whole episode with ECBS in :meth:`reset` and replays it in :meth:`act`.

    Reads the map, positions and goals from ``env.unwrapped`` (a
    :class:`~edrd_sb3.envs.formation.FormationEnv`). When the env's positions no longer match the
    plan (e.g. actions were overridden), it plans again from where the agents are. Agents stay once
    at their goal.

    :param env: the formation env the expert acts in (possibly wrapped)
    :param w: ECBS suboptimality factor
    :param max_expansions: ECBS expansion budget before the prioritized-planning fallback
    :param time_limit: ECBS time limit in seconds before the fallback
    :param formation_aware: break low-level ties towards the formation slot
    """

    def __init__(
        self,
        env: ParallelEnv,
        w: float = 1.3,
        max_expansions: int = 200_000,
        time_limit: float = 20.0,
        formation_aware: bool = True,
    ) -> None:
        self.env = env
        self.w = w
        self.max_expansions = max_expansions
        self.time_limit = time_limit
        self.formation_aware = formation_aware
        self.plan: Optional[PlanResult] = None
        self._step = 0

    def _base(self):
        base = self.env.unwrapped
        for attr in ("obstacles", "positions", "goals", "goal_distances", "possible_agents"):
            if not hasattr(base, attr):
                raise TypeError(
                    f"FormationExpert needs a FormationEnv (missing {attr!r} on {type(base).__name__}); "
                    "build the env with edrd_sb3.envs.formation.FormationEnv."
                )
        return base

    def _replan(self) -> None:
        base = self._base()
        positions = [tuple(p) for p in base.positions.tolist()]
        goals = [tuple(g) for g in base.goals.tolist()]
        self.plan = plan_paths(
            ~base.obstacles,
            positions,
            goals,
            w=self.w,
            max_expansions=self.max_expansions,
            time_limit=self.time_limit,
            formation=[tuple(f) for f in base.formation.astype(int).tolist()] if self.formation_aware else None,
            heuristics=list(base.goal_distances),
        )
        self._step = 0

    def reset(self, env: ParallelEnv, observations: Observations, seed: Optional[int] = None) -> None:
        self.env = env
        self._replan()

    def act(self, observations: Observations) -> Actions:
        if self.plan is None:
            raise RuntimeError("Call reset(env, observations) after env.reset() before act().")
        base = self._base()
        paths = self.plan.paths
        here = [tuple(p) for p in base.positions.tolist()]
        t = min(self._step, len(paths[0]) - 1)
        if any(here[i] != tuple(paths[i][t]) for i in range(len(paths))):
            self._replan()
            paths, t = self.plan.paths, 0
        nxt = min(t + 1, len(paths[0]) - 1)
        self._step = t + 1
        actions: Dict[str, int] = {}
        for i, agent in enumerate(base.possible_agents):
            move = (paths[i][nxt][0] - paths[i][t][0], paths[i][nxt][1] - paths[i][t][1])
            if agent in observations:
                actions[agent] = _ACTION_OF_MOVE[move]
        return actions


__all__ = ["FormationExpert"]
