"""Action masks carried in the observation: a flat ``Box`` ``[observation | mask]`` that declares its mask.

SuperSuit vectorises only flat ``Box`` observations and drops ``info`` masks on the way to SB3, so an
env with illegal actions appends its legal-action mask (1 legal, 0 illegal, one entry per discrete
action) to each agent's observation and declares it with :class:`MaskedBox`. The policies of
:mod:`edrd_sb3.sb3.action_mask` read the declared slice; demonstrations and the discriminator see
the observation without it (:func:`strip_action_mask`) and only the action taken.

A space declares a mask slice through two attributes, ``mask_start`` and ``mask_dim``
(:class:`MaskedBox`, and :class:`~edrd_sb3.sb3.central_state.CentralStateBox` built on one).
A row whose mask allows nothing (e.g. the zero observation :class:`~edrd_sb3.envs.dead_agents.KeepDeadAgents`
gives a dead agent, whose action is ignored) counts as allowing everything.
"""

from typing import Optional

import numpy as np
from gymnasium import spaces


class MaskedBox(spaces.Box):
    """
    A flat ``Box`` ``[observation | action mask]``: the last ``mask_dim`` entries are 0/1, one per action.

    :param obs_space: the observation without the mask (a flat ``Box``)
    :param n_actions: number of discrete actions (length of the mask)
    """

    def __init__(self, obs_space: spaces.Box, n_actions: int):
        if len(obs_space.shape) != 1:
            raise ValueError(f"An action mask needs a flat Box observation, got shape {obs_space.shape}.")
        low = np.concatenate([obs_space.low, np.zeros(n_actions)]).astype(np.float32)
        high = np.concatenate([obs_space.high, np.ones(n_actions)]).astype(np.float32)
        super().__init__(low, high, dtype=np.float32)
        self.mask_dim = int(n_actions)

    @property
    def mask_start(self) -> int:
        return int(self.shape[0]) - self.mask_dim

    @property
    def obs_space(self) -> spaces.Box:
        """The observation without the mask (the first ``mask_start`` entries)."""
        return spaces.Box(self.low[: self.mask_start], self.high[: self.mask_start], dtype=np.float32)

    def __repr__(self) -> str:
        return f"MaskedBox(obs_dim={self.mask_start}, mask_dim={self.mask_dim})"


def mask_slice(space: spaces.Space) -> Optional[slice]:
    """The entries of an observation of ``space`` that hold the action mask, or ``None`` when it declares none."""
    mask_dim = int(getattr(space, "mask_dim", 0) or 0)
    if mask_dim == 0:
        return None
    start = int(space.mask_start)  # type: ignore[attr-defined]
    return slice(start, start + mask_dim)


def unmasked_space(space: spaces.Space) -> spaces.Space:
    """The observation space without the mask (a :class:`MaskedBox`'s ``obs_space``), else ``space``."""
    return space.obs_space if isinstance(space, MaskedBox) else space


def strip_action_mask(obs: np.ndarray, space: spaces.Space) -> np.ndarray:
    """Observations of ``space`` (``(..., dim)``) without the trailing mask of a :class:`MaskedBox`."""
    if not isinstance(space, MaskedBox):
        return obs
    return np.asarray(obs)[..., : space.mask_start]


def with_action_mask(obs: np.ndarray, masks: Optional[np.ndarray], space: spaces.Space) -> np.ndarray:
    """
    Observations without a mask ``(..., obs_dim)`` made observations of ``space``: the masks appended
    (all actions legal when ``masks`` is ``None``); unchanged when ``space`` is no :class:`MaskedBox`.
    """
    if not isinstance(space, MaskedBox):
        return obs
    obs = np.asarray(obs, dtype=np.float32)
    if masks is None:
        masks = np.ones((*obs.shape[:-1], space.mask_dim), dtype=np.float32)
    return np.concatenate([obs, np.asarray(masks, dtype=np.float32)], axis=-1)


def legal_actions(obs: np.ndarray, space: spaces.Space) -> Optional[np.ndarray]:
    """The boolean masks ``(..., mask_dim)`` in observations of ``space`` (an all-zero row counts as all legal)."""
    where = mask_slice(space)
    if where is None:
        return None
    masks = np.asarray(obs)[..., where] > 0.5
    return masks | ~masks.any(axis=-1, keepdims=True)
