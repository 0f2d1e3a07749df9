"""Policies that never choose an illegal action, from a mask carried in the observation.

SB3's PPO ignores action masks and sb3-contrib's ``MaskablePPO`` cannot get them through SuperSuit
(masks live in infos, which SuperSuit's vectorised env does not hand to ``MaskablePPO``). Here the
observation declares its mask slice (:class:`~edrd_sb3.envs.action_mask.MaskedBox`, or a
:class:`~edrd_sb3.sb3.central_state.CentralStateBox` built on one) and the policy sets the logits of
illegal actions to :data:`MASKED_LOGIT` before the distribution is built, in rollouts, training
(``evaluate_actions``), ``predict`` (deterministic or not) and behaviour cloning alike.
:class:`ActionMaskVecNormalize` normalises everything but the mask.
"""

from typing import Any, Optional

import numpy as np
import torch as th
from gymnasium import spaces
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from stable_baselines3.common.distributions import Distribution
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.running_mean_std import RunningMeanStd
from stable_baselines3.common.type_aliases import Schedule
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3.envs.action_mask import mask_slice
from edrd_sb3.sb3.recurrent import SegmentedSequencesMixin

MASKED_LOGIT = -1e8


def masked_logits(logits: th.Tensor, mask: th.Tensor) -> th.Tensor:
    """
    ``logits`` with illegal actions (``mask`` False) set to :data:`MASKED_LOGIT`; a row with no
    legal action is left as it is (a dead agent's action is ignored anyway).

    :param logits: ``(batch, n_actions)``
    :param mask: boolean ``(batch, n_actions)``
    """
    mask = mask | ~mask.any(dim=-1, keepdim=True)
    return th.where(mask, logits, th.full_like(logits, MASKED_LOGIT))


def observed_mask(obs: th.Tensor, where: slice) -> th.Tensor:
    """
    The boolean action masks in a batch of observations.

    :raises ValueError: when the slice holds other values than 0 and 1 (e.g. a plain ``VecNormalize``
        normalised it: use :class:`ActionMaskVecNormalize`)
    """
    values = th.flatten(obs, start_dim=1)[:, where]
    legal = values > 0.5
    if not th.all(legal | (values == 0.0)):
        raise ValueError(
            "The action-mask part of the observation holds values other than 0 and 1: it was normalised. "
            "Use edrd_sb3.sb3.action_mask.ActionMaskVecNormalize instead of VecNormalize."
        )
    return legal


class ActionMaskMixin:
    """Masks the action logits from the observation's declared mask slice (no-op when it declares none)."""

    observation_space: spaces.Space
    action_net: th.nn.Module
    action_dist: Any
    _action_mask: Optional[th.Tensor] = None

    def _check_mask_space(self) -> Optional[slice]:
        where = mask_slice(self.observation_space)
        if where is not None:
            n = getattr(self.action_space, "n", None)  # type: ignore[attr-defined]
            if not isinstance(self.action_space, spaces.Discrete) or where.stop - where.start != n:  # type: ignore[attr-defined]
                raise ValueError(
                    f"An action mask of {where.stop - where.start} entries needs a Discrete action space of that "
                    f"size, got {self.action_space}."  # type: ignore[attr-defined]
                )
        return where

    def _with_mask(self, method: Any, obs: th.Tensor, *args: Any, **kwargs: Any) -> Any:
        where = self._check_mask_space()
        if where is None:
            return method(obs, *args, **kwargs)
        previous, self._action_mask = self._action_mask, observed_mask(obs, where)
        try:
            return method(obs, *args, **kwargs)
        finally:
            self._action_mask = previous

    def forward(self, obs: th.Tensor, *args: Any, **kwargs: Any) -> Any:
        return self._with_mask(super().forward, obs, *args, **kwargs)  # type: ignore[misc]

    def get_distribution(self, obs: th.Tensor, *args: Any, **kwargs: Any) -> Any:
        return self._with_mask(super().get_distribution, obs, *args, **kwargs)  # type: ignore[misc]

    def evaluate_actions(self, obs: th.Tensor, *args: Any, **kwargs: Any) -> Any:
        return self._with_mask(super().evaluate_actions, obs, *args, **kwargs)  # type: ignore[misc]

    def _get_action_dist_from_latent(self, latent_pi: th.Tensor) -> Distribution:
        if self._action_mask is None:
            return super()._get_action_dist_from_latent(latent_pi)  # type: ignore[misc]
        logits = masked_logits(self.action_net(latent_pi), self._action_mask)
        return self.action_dist.proba_distribution(action_logits=logits)


class MaskedActorCriticPolicy(ActionMaskMixin, ActorCriticPolicy):
    """SB3's ``ActorCriticPolicy`` (``"MlpPolicy"``) that masks illegal actions (PPO, A2C)."""


class MaskedRecurrentActorCriticPolicy(ActionMaskMixin, SegmentedSequencesMixin, RecurrentActorCriticPolicy):
    """
    sb3-contrib's ``RecurrentActorCriticPolicy`` (``"MlpLstmPolicy"``) that masks illegal actions
    (RecurrentPPO). Takes the arguments of ``RecurrentActorCriticPolicy``.

    :param observation_space: observation space (may declare an action mask)
    :param action_space: action space
    :param lr_schedule: learning-rate schedule
    """

    def __init__(self, observation_space: spaces.Space, action_space: spaces.Space, lr_schedule: Schedule, **kwargs: Any):
        # defined (not inherited) so a saved model names this class: policies.detect_algo reads it
        super().__init__(observation_space, action_space, lr_schedule, **kwargs)


class ActionMaskVecNormalize(VecNormalize):
    """``VecNormalize`` that leaves the declared action-mask slice of the observation as it is."""

    def _keep_mask(self, transformed: np.ndarray, obs: np.ndarray) -> np.ndarray:
        where = mask_slice(self.observation_space)
        if where is not None:
            transformed[..., where] = np.asarray(obs)[..., where]
        return transformed

    def _normalize_obs(self, obs: np.ndarray, obs_rms: RunningMeanStd) -> np.ndarray:
        return self._keep_mask(super()._normalize_obs(obs, obs_rms), obs)

    def _unnormalize_obs(self, obs: np.ndarray, obs_rms: RunningMeanStd) -> np.ndarray:
        return self._keep_mask(super()._unnormalize_obs(obs, obs_rms), obs)
