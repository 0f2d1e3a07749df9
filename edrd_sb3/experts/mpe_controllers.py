"""
Scripted experts for the MPE tasks (``spread`` and ``communication``).

Both act from each agent's own observation only; the constructors read constants (time step,
damping, acceleration, agent and landmark counts, landmark colours) off the env.
"""

import itertools
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple

import numpy as np
from pettingzoo.utils.env import ParallelEnv
from scipy.optimize import linear_sum_assignment

from edrd_sb3.experts.base import Actions, Expert, Observations

# Unit force of mpe2's discrete actions: no-op, -x, +x, -y, +y (``SimpleEnv._set_action``).
MOVES = np.array([[0.0, 0.0], [-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0]])
# mpe2 multiplies the unit force by this when an agent has no ``accel`` of its own.
DEFAULT_SENSITIVITY = 5.0


def _mpe_world(env: ParallelEnv, expert: str) -> Any:
    """The mpe2 ``World`` behind ``env`` (through PettingZoo and SuperSuit wrappers)."""
    world = getattr(env.unwrapped, "world", None)
    if world is None:
        raise TypeError(
            f"{expert} needs an mpe2 env (env.unwrapped.world), got {type(env.unwrapped).__name__}. "
            "Build it with edrd_sb3.envs.make_parallel_env(...)."
        )
    return world


def _require_discrete(env: ParallelEnv, expert: str, min_actions: Dict[str, int]) -> None:
    """Check that each agent in ``min_actions`` has a ``Discrete`` action space with at least that many actions."""
    for agent, min_n in min_actions.items():
        space = env.action_space(agent)
        if getattr(space, "n", 0) < min_n:
            raise ValueError(
                f"{expert} needs discrete actions (Discrete({min_n}) or larger), but agent {agent!r} has "
                f"{space}. Create the env with continuous_actions=False."
            )


@dataclass(frozen=True)
class PointMass:
    """
    mpe2's integration of one agent (``World.integrate_state``): the position moves with the
    velocity of the previous step, then the velocity is damped and pushed by the action's force.

    :param dt: simulation time step
    :param damping: fraction of the velocity lost each step
    :param accel: velocity gained per unit of time from one discrete action (sensitivity / mass)
    :param max_speed: speed limit, ``None`` for none
    """

    dt: float
    damping: float
    accel: float
    max_speed: Optional[float] = None

    @classmethod
    def of_agent(cls, world: Any, agent: Any) -> "PointMass":
        """The dynamics of ``agent`` (an mpe2 ``Agent``) in ``world``."""
        sensitivity = DEFAULT_SENSITIVITY if agent.accel is None else float(agent.accel)
        return cls(
            dt=float(world.dt),
            damping=float(world.damping),
            accel=sensitivity / float(agent.mass),
            max_speed=None if agent.max_speed is None else float(agent.max_speed),
        )


class LookAheadController:
    """
    Steers a point mass to a target with mpe2's five discrete actions.

    Every sequence of ``horizon`` actions is simulated with the env's own dynamics; each is scored
    by the distances to the target it passes through plus the distance of the point where it
    would coast to rest afterwards (so that it brakes in time instead of overshooting). The first
    action of the best sequence is taken; ties go to the lower action, so at rest on the target the
    agent stays put (action 0).

    :param dynamics: the agent's point-mass dynamics
    :param horizon: number of actions looked ahead (``5 ** horizon`` sequences are scored)
    """

    def __init__(self, dynamics: PointMass, horizon: int = 3) -> None:
        if horizon < 1:
            raise ValueError(f"horizon must be at least 1, got {horizon}.")
        self.dynamics = dynamics
        self.horizon = horizon
        # [n_sequences, horizon] action indices, lexicographic so that sequences starting with 0 come first
        self._sequences = np.array(list(itertools.product(range(len(MOVES)), repeat=horizon)), dtype=np.int64)

    def act(self, velocity: np.ndarray, target: np.ndarray) -> int:
        """
        :param velocity: the agent's velocity, shape (2,)
        :param target: the target's position relative to the agent, shape (2,)
        :return: the discrete action (0..4)
        """
        dyn = self.dynamics
        target = np.asarray(target, dtype=np.float64)
        n = len(self._sequences)
        vel = np.broadcast_to(np.asarray(velocity, dtype=np.float64), (n, 2)).copy()
        # the next position does not depend on this step's action
        pos = vel * dyn.dt
        cost = np.zeros(n)
        for step in range(self.horizon):
            vel = vel * (1.0 - dyn.damping) + MOVES[self._sequences[:, step]] * dyn.accel * dyn.dt
            if dyn.max_speed is not None:
                speed = np.linalg.norm(vel, axis=1, keepdims=True)
                vel = np.where(speed > dyn.max_speed, vel / np.maximum(speed, 1e-12) * dyn.max_speed, vel)
            pos = pos + vel * dyn.dt
            cost += np.linalg.norm(pos - target, axis=1)
        # coasting afterwards adds vel * (1 - damping) * dt * (1 + (1 - damping) + ...)
        rest = pos + vel * (1.0 - dyn.damping) * dyn.dt / dyn.damping if dyn.damping > 0 else pos
        cost += np.linalg.norm(rest - target, axis=1)
        return int(self._sequences[int(np.argmin(cost)), 0])


class SpreadExpert(Expert):
    """
    Expert for ``spread`` (mpe2 ``simple_spread_v4``): agents split the landmarks by an optimal
    assignment (Hungarian algorithm on agent-landmark distances) and each steers to its own with a
    :class:`LookAheadController`.

    Each agent rebuilds every agent's and landmark's position relative to itself from its own
    observation ``[self_vel, self_pos, landmark_rel_pos * N, other_agent_rel_pos * (N-1), comm]``,
    so all agents compute the same assignment without talking to each other.

    :param env: the ``spread`` ParallelEnv (full observability, discrete actions)
    :param horizon: look-ahead of the controller, in steps
    """

    def __init__(self, env: ParallelEnv, horizon: int = 3) -> None:
        world = _mpe_world(env, "SpreadExpert")
        _require_discrete(env, "SpreadExpert", {agent: len(MOVES) for agent in env.possible_agents})
        scenario = getattr(env.unwrapped, "scenario", None)
        for option in ("num_agent_neighbors", "num_landmark_neighbors"):
            if getattr(scenario, option, None) is not None:
                raise ValueError(
                    f"SpreadExpert needs full observability, but the env was made with {option}="
                    f"{getattr(scenario, option)}. Create it with {option}=None."
                )
        self.agents = list(env.possible_agents)
        self.n_agents = len(world.agents)
        self.n_landmarks = len(world.landmarks)
        if self.n_agents != self.n_landmarks:
            raise ValueError(
                f"SpreadExpert needs as many landmarks as agents, got {self.n_landmarks} and {self.n_agents}."
            )
        expected = 4 + 2 * self.n_landmarks + (2 + world.dim_c) * (self.n_agents - 1)
        shape = env.observation_space(self.agents[0]).shape
        if shape != (expected,):
            raise ValueError(
                f"SpreadExpert expects observations of shape ({expected},) for {self.n_agents} agents and "
                f"{self.n_landmarks} landmarks, got {shape}."
            )
        self.controllers = {
            name: LookAheadController(PointMass.of_agent(world, agent), horizon)
            for name, agent in zip(self.agents, world.agents)
        }

    def assignment(self, agent: str, observation: np.ndarray) -> np.ndarray:
        """
        The landmark of every agent (in ``possible_agents`` order), as ``agent`` computes it.

        :param agent: the observing agent
        :param observation: its observation
        :return: landmark index per agent, shape (n_agents,)
        """
        agents_rel, landmarks_rel = self._positions(agent, np.asarray(observation, dtype=np.float64))
        return self._assign(agents_rel, landmarks_rel)

    def act(self, observations: Observations) -> Actions:
        actions = {}
        for agent, obs in observations.items():
            obs = np.asarray(obs, dtype=np.float64)
            agents_rel, landmarks_rel = self._positions(agent, obs)
            target = landmarks_rel[self._assign(agents_rel, landmarks_rel)[self.agents.index(agent)]]
            actions[agent] = self.controllers[agent].act(obs[0:2], target)
        return actions

    def _positions(self, agent: str, obs: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Positions of all agents (global order, ``agent`` at zero) and of the landmarks, relative to ``agent``."""
        if agent not in self.controllers:
            raise KeyError(f"Unknown agent {agent!r}; the env's agents are {self.agents}.")
        n_lm, n_ag = self.n_landmarks, self.n_agents
        landmarks_rel = obs[4 : 4 + 2 * n_lm].reshape(n_lm, 2)
        others_rel = obs[4 + 2 * n_lm : 4 + 2 * n_lm + 2 * (n_ag - 1)].reshape(n_ag - 1, 2)
        agents_rel = np.insert(others_rel, self.agents.index(agent), 0.0, axis=0)
        return agents_rel, landmarks_rel

    def _assign(self, agents_rel: np.ndarray, landmarks_rel: np.ndarray) -> np.ndarray:
        """Minimum-total-distance matching of agents to landmarks (as many of each): landmark index per agent."""
        dists = np.linalg.norm(agents_rel[:, None, :] - landmarks_rel[None, :, :], axis=-1)
        _, cols = linear_sum_assignment(dists)  # rows come back as 0..n_agents-1
        return cols


class CommunicationExpert(Expert):
    """
    Expert for ``communication`` (mpe2 ``simple_speaker_listener_v4``, padded by
    :func:`edrd_sb3.envs.make_parallel_env`).

    The speaker observes the goal landmark's colour and says its index (action ``k`` sends the
    one-hot message ``k``). The listener observes ``[self_vel, landmark_rel_pos * L, message]``,
    decodes the message and steers to that landmark with a :class:`LookAheadController`; before
    the first message arrives (the first step) it heads for the landmarks' centroid, which
    minimises the expected squared distance to a goal it cannot know yet.

    :param env: the ``communication`` ParallelEnv (discrete actions, padded or not)
    :param horizon: look-ahead of the listener's controller, in steps
    """

    def __init__(self, env: ParallelEnv, horizon: int = 3) -> None:
        world = _mpe_world(env, "CommunicationExpert")
        speakers = [a for a in world.agents if not a.movable]
        listeners = [a for a in world.agents if a.movable]
        if len(speakers) != 1 or len(listeners) != 1:
            raise ValueError(
                "CommunicationExpert needs one immovable speaker and one movable listener, got "
                f"{len(speakers)} and {len(listeners)}."
            )
        self.speaker, self.listener = speakers[0].name, listeners[0].name
        self.n_landmarks = len(world.landmarks)
        _require_discrete(env, "CommunicationExpert", {self.speaker: world.dim_c, self.listener: len(MOVES)})
        if world.dim_c < self.n_landmarks:
            raise ValueError(f"{world.dim_c} message symbols cannot name {self.n_landmarks} landmarks.")
        # landmark colours are constants of the scenario; the speaker matches the goal colour to them
        self.landmark_colors = np.array([lm.color for lm in world.landmarks], dtype=np.float64)
        self.dim_c = world.dim_c
        self.controller = LookAheadController(PointMass.of_agent(world, listeners[0]), horizon)

    def act(self, observations: Observations) -> Actions:
        actions = {}
        for agent, obs in observations.items():
            obs = np.asarray(obs, dtype=np.float64)
            if agent == self.speaker:
                actions[agent] = self.speak(obs)
            elif agent == self.listener:
                actions[agent] = self.listen(obs)
            else:
                raise KeyError(f"Unknown agent {agent!r}; expected {self.speaker!r} or {self.listener!r}.")
        return actions

    def speak(self, observation: np.ndarray) -> int:
        """The speaker's action: the index of the landmark whose colour is the observed goal colour."""
        goal_color = observation[: self.landmark_colors.shape[1]]
        return int(np.argmin(np.linalg.norm(self.landmark_colors - goal_color, axis=1)))

    def listen(self, observation: np.ndarray) -> int:
        """The listener's action: steer to the landmark named by the heard message (centroid if none)."""
        n_lm = self.n_landmarks
        landmarks_rel = observation[2 : 2 + 2 * n_lm].reshape(n_lm, 2)
        message = observation[2 + 2 * n_lm : 2 + 2 * n_lm + self.dim_c]
        if np.any(message[:n_lm] > 0):
            target = landmarks_rel[int(np.argmax(message[:n_lm]))]
        else:
            target = landmarks_rel.mean(axis=0)
        return self.controller.act(observation[0:2], target)
