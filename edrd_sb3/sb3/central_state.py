"""``CentralStateVecEnv``: every slot observes ``[local obs | team's global state | one-hot agent index]``.

The input of a centralised critic (MAPPO). It sits above :class:`~edrd_sb3.EDRDRewardWrapper` (the
discriminator scores the local observation) and below ``VecNormalize`` (which normalises every part).
The observation space is a :class:`CentralStateBox`, a ``Box`` that declares the split, so
:class:`~edrd_sb3.sb3.central_critic.CentralCriticPolicy` can read only the local part in its actor.
Acting needs only the local part: :func:`pad_local_obs` fills the rest with zeros (demonstrations,
behaviour cloning, experts, evaluation and GIFs all stay on local observations).
"""

from typing import Any, Dict, List, Optional

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from edrd_sb3.core.layout import TeamLayout
from edrd_sb3.envs.action_mask import MaskedBox
from edrd_sb3.envs.global_state import RESET_STATE_KEY, STATE_KEY
from edrd_sb3.sb3.vec_env import PettingZooVecEnv, find_wrapper


class CentralStateBox(spaces.Box):
    """
    A flat ``Box`` ``[local obs | global state | one-hot agent index]`` that declares its split.
    A :class:`~edrd_sb3.envs.action_mask.MaskedBox` local space keeps its mask declared (``mask_start``,
    ``mask_dim``: the end of the local part).

    :param local_space: the agent's own observation space (a flat ``Box``, possibly a ``MaskedBox``)
    :param state_space: the space of the team's global state (a flat ``Box``)
    :param n_agents: agents of a team (length of the one-hot index)
    """

    mask_dim = 0  # models pickled before masks existed have none

    def __init__(self, local_space: spaces.Box, state_space: spaces.Box, n_agents: int):
        if len(local_space.shape) != 1 or len(state_space.shape) != 1:
            raise ValueError(
                f"A central state needs flat Box observations and states, got {local_space.shape} and {state_space.shape}."
            )
        low = np.concatenate([local_space.low, state_space.low, np.zeros(n_agents)]).astype(np.float32)
        high = np.concatenate([local_space.high, state_space.high, np.ones(n_agents)]).astype(np.float32)
        super().__init__(low, high, dtype=np.float32)
        self.local_dim = int(local_space.shape[0])
        self.state_dim = int(state_space.shape[0])
        self.n_agents = int(n_agents)
        self.mask_dim = int(getattr(local_space, "mask_dim", 0) or 0)

    @property
    def mask_start(self) -> int:
        return self.local_dim - self.mask_dim

    @property
    def local_space(self) -> spaces.Box:
        """The agent's own observation space (the first ``local_dim`` entries)."""
        local = spaces.Box(self.low[: self.local_dim], self.high[: self.local_dim], dtype=np.float32)
        if self.mask_dim:
            return MaskedBox(spaces.Box(local.low[: self.mask_start], local.high[: self.mask_start]), self.mask_dim)
        return local

    def __repr__(self) -> str:
        return f"CentralStateBox(local_dim={self.local_dim}, state_dim={self.state_dim}, n_agents={self.n_agents})"


def local_observation_space(space: spaces.Space) -> spaces.Space:
    """The part of ``space`` an actor reads: the local part of a :class:`CentralStateBox`, else ``space``."""
    return space.local_space if isinstance(space, CentralStateBox) else space


def pad_local_obs(obs: np.ndarray, space: spaces.Space) -> np.ndarray:
    """
    Local observations ``(batch, local_dim)`` padded with zeros to a :class:`CentralStateBox`'s size
    (for acting: the actor reads only the local part); unchanged for any other space.

    :param obs: a batch of local observations
    :param space: the model's observation space
    """
    if not isinstance(space, CentralStateBox):
        return obs
    obs = np.asarray(obs)
    if obs.shape[-1] != space.local_dim:
        raise ValueError(f"Expected local observations of size {space.local_dim}, got shape {obs.shape}.")
    padded = np.zeros((*obs.shape[:-1], space.shape[0]), dtype=np.float32)
    padded[..., : space.local_dim] = obs
    return padded


class CentralStateVecEnv(VecEnvWrapper):
    """
    Append the team's global state and the agent's one-hot index to every slot's observation.

    The global state is the env's ``state()`` when the VecEnv was built with
    ``make_vec_env(..., state_info=True)`` and the env has one (read from the infos, see
    :class:`~edrd_sb3.envs.global_state.StateInInfo`), else the concatenation of the team's
    observations in slot order. ``terminal_observation`` gets the terminal state, ``reset_infos``
    and the infos lose the state entries.

    :param venv: the VecEnv (e.g. an :class:`~edrd_sb3.EDRDRewardWrapper`) with flat Box observations
    :param layout: its slot layout (default: the one :func:`~edrd_sb3.make_vec_env` recorded)
    """

    def __init__(self, venv: VecEnv, layout: Optional[TeamLayout] = None):
        base = find_wrapper(venv, PettingZooVecEnv)
        if layout is None:
            if base is None:
                raise ValueError("Pass layout= (the VecEnv was not built by edrd_sb3.make_vec_env).")
            layout = base.layout
        if layout.num_envs != venv.num_envs:
            raise ValueError(f"The layout describes {layout.num_envs} slots but the VecEnv has {venv.num_envs}.")
        local = venv.observation_space
        if not isinstance(local, spaces.Box) or len(local.shape) != 1:
            raise ValueError(f"CentralStateVecEnv needs flat Box observations, got {local}.")
        self.layout = layout
        self._base = base
        env_state = getattr(base, "state_space", None)
        self.state_from_env = env_state is not None
        if env_state is None:  # the team's observations, in slot order
            n = layout.n_agents
            env_state = spaces.Box(np.tile(local.low, n), np.tile(local.high, n), dtype=np.float32)
        super().__init__(venv, observation_space=CentralStateBox(local, env_state, layout.n_agents))
        self._one_hot = np.tile(np.eye(layout.n_agents, dtype=np.float32), (layout.n_teams, 1))

    @property
    def local_dim(self) -> int:
        return self.observation_space.local_dim

    @property
    def state_dim(self) -> int:
        return self.observation_space.state_dim

    @property
    def n_agents(self) -> int:
        return self.layout.n_agents

    def _team_concat(self, obs: np.ndarray) -> np.ndarray:
        per_team = self.layout.to_teams(np.asarray(obs, dtype=np.float32)).reshape(self.layout.n_teams, -1)
        return np.repeat(per_team, self.layout.n_agents, axis=0)

    def _states(self, obs: np.ndarray, infos: List[Dict[str, Any]], reset: bool) -> np.ndarray:
        """The state behind ``obs`` for every slot (after a reset or an automatic reset: the reset state)."""
        if not self.state_from_env:
            return self._team_concat(obs)
        states = []
        for info in infos:
            state = info.pop(RESET_STATE_KEY, None)
            if state is None and not reset:
                state = info.get(STATE_KEY)
            if state is None:
                raise KeyError("A slot's info has no global state: build the VecEnv with make_vec_env(..., state_info=True).")
            states.append(state)
        return np.stack(states).astype(np.float32)

    def _augment(self, obs: np.ndarray, states: np.ndarray) -> np.ndarray:
        return np.concatenate([np.asarray(obs, dtype=np.float32), states, self._one_hot], axis=1)

    def reset(self) -> VecEnvObs:
        obs = self.venv.reset()
        infos = [dict(info) for info in (getattr(self._base, "reset_infos", None) or [{}] * self.num_envs)]
        if self.state_from_env and len(infos) != self.num_envs:
            raise KeyError("The VecEnv below has no reset_infos with the global state.")
        states = self._states(obs, infos, reset=True)
        self.reset_infos = infos
        return self._augment(obs, states)

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        ended = np.flatnonzero(dones)
        if len(ended):
            terminal = np.stack([np.asarray(infos[slot]["terminal_observation"], dtype=np.float32) for slot in ended])
            if self.state_from_env:
                terminal_states = np.stack([infos[slot][STATE_KEY] for slot in ended]).astype(np.float32)
            else:  # a team's slots end together (SuperSuit resets a whole env copy)
                all_terminal = np.array(obs, dtype=np.float32, copy=True)
                all_terminal[ended] = terminal
                terminal_states = self._team_concat(all_terminal)[ended]
            augmented = np.concatenate([terminal, terminal_states, self._one_hot[ended]], axis=1)
            for row, slot in enumerate(ended):
                infos[slot]["terminal_observation"] = augmented[row]
        states = self._states(obs, infos, reset=False)
        for info in infos:
            info.pop(STATE_KEY, None)
        return self._augment(obs, states), rewards, dones, infos
