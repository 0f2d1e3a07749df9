"""Centralised-critic policies (MAPPO) for stock PPO / A2C and sb3-contrib RecurrentPPO.

The observation is a :class:`~edrd_sb3.sb3.central_state.CentralStateBox`
``[local obs | global state | one-hot agent index]`` (see
:class:`~edrd_sb3.sb3.central_state.CentralStateVecEnv`). Through SB3's own extension points
(separate features extractors, ``share_features_extractor=False``) the actor reads only the local
part and the critic only the global state and the agent index. The recurrent policy gives the
critic an LSTM of its own over that input. When the local part carries an action mask
(:mod:`edrd_sb3.envs.action_mask`), illegal actions get probability 0.
"""

from typing import Any, Dict, Tuple

import torch as th
from gymnasium import spaces
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor, MlpExtractor
from stable_baselines3.common.type_aliases import Schedule
from torch import nn

from edrd_sb3.sb3.action_mask import ActionMaskMixin
from edrd_sb3.sb3.central_state import CentralStateBox
from edrd_sb3.sb3.recurrent import SegmentedSequencesMixin


class SliceExtractor(BaseFeaturesExtractor):
    """
    Features ``obs[:, start:stop]`` of a flat ``Box`` observation.

    :param observation_space: the flat ``Box``
    :param start: first entry
    :param stop: one past the last entry
    """

    def __init__(self, observation_space: spaces.Box, start: int, stop: int):
        super().__init__(observation_space, features_dim=stop - start)
        self.start, self.stop = int(start), int(stop)

    def forward(self, observations: th.Tensor) -> th.Tensor:
        return th.flatten(observations, start_dim=1)[:, self.start : self.stop]


class SplitMlpExtractor(nn.Module):
    """
    SB3's ``MlpExtractor`` for an actor and a critic whose inputs differ in size.

    :param actor_dim: size of the actor's features
    :param critic_dim: size of the critic's features
    :param net_arch: as for ``MlpExtractor`` (a list, or ``dict(pi=[...], vf=[...])``)
    :param activation_fn: activation between layers
    :param device: torch device
    """

    def __init__(self, actor_dim: int, critic_dim: int, net_arch: Any, activation_fn: type, device: Any = "auto"):
        super().__init__()
        actor = MlpExtractor(actor_dim, net_arch, activation_fn, device)
        critic = MlpExtractor(critic_dim, net_arch, activation_fn, device)
        self.policy_net, self.latent_dim_pi = actor.policy_net, actor.latent_dim_pi
        self.value_net, self.latent_dim_vf = critic.value_net, critic.latent_dim_vf

    def forward(self, features: Tuple[th.Tensor, th.Tensor]) -> Tuple[th.Tensor, th.Tensor]:
        pi_features, vf_features = features
        return self.forward_actor(pi_features), self.forward_critic(vf_features)

    def forward_actor(self, features: th.Tensor) -> th.Tensor:
        return self.policy_net(features)

    def forward_critic(self, features: th.Tensor) -> th.Tensor:
        return self.value_net(features)


def _central_split(observation_space: spaces.Space) -> CentralStateBox:
    if not isinstance(observation_space, CentralStateBox):
        raise TypeError(
            f"A centralised-critic policy needs a CentralStateBox observation space, got {observation_space}: "
            "wrap the VecEnv in edrd_sb3.sb3.central_state.CentralStateVecEnv (below VecNormalize)."
        )
    return observation_space


def _extractor_kwargs(observation_space: spaces.Space, kwargs: Dict[str, Any]) -> Dict[str, Any]:
    """The actor's extractor (the local slice), not shared; refuses another extractor."""
    split = _central_split(observation_space)
    fixed = dict(
        features_extractor_class=SliceExtractor,
        features_extractor_kwargs=dict(start=0, stop=split.local_dim),
        share_features_extractor=False,
    )
    for key, value in fixed.items():
        if key in kwargs and kwargs[key] != value:
            raise ValueError(f"A centralised-critic policy sets {key} itself (got {kwargs[key]!r}).")
    return {**kwargs, **fixed}


class _CentralCriticMixin:
    """The critic's features extractor: global state and agent index, ``obs[:, local_dim:]``."""

    observation_space: CentralStateBox

    def _build(self, lr_schedule: Schedule) -> None:
        self.vf_features_extractor = SliceExtractor(
            self.observation_space, self.observation_space.local_dim, self.observation_space.shape[0]
        )
        super()._build(lr_schedule)  # type: ignore[misc]


class CentralCriticPolicy(ActionMaskMixin, _CentralCriticMixin, ActorCriticPolicy):
    """
    ``ActorCriticPolicy`` with a centralised critic: the actor sees the local observation, the
    critic the team's global state and the agent's index (for PPO and A2C). Takes the keyword
    arguments of ``ActorCriticPolicy`` except the features extractor, which it sets.

    :param observation_space: a :class:`~edrd_sb3.sb3.central_state.CentralStateBox`
    :param action_space: action space
    :param lr_schedule: learning-rate schedule
    """

    def __init__(self, observation_space: spaces.Space, action_space: spaces.Space, lr_schedule: Schedule, **kwargs: Any):
        super().__init__(observation_space, action_space, lr_schedule, **_extractor_kwargs(observation_space, kwargs))

    def _build_mlp_extractor(self) -> None:
        self.mlp_extractor = SplitMlpExtractor(
            self.pi_features_extractor.features_dim,
            self.vf_features_extractor.features_dim,
            net_arch=self.net_arch,
            activation_fn=self.activation_fn,
            device=self.device,
        )


class RecurrentCentralCriticPolicy(ActionMaskMixin, _CentralCriticMixin, SegmentedSequencesMixin, RecurrentActorCriticPolicy):
    """
    sb3-contrib's ``RecurrentActorCriticPolicy`` with a centralised critic: the actor LSTM reads the
    local observation, the critic's own LSTM the global state and the agent index (for
    RecurrentPPO). Takes the keyword arguments of ``RecurrentActorCriticPolicy`` except the
    features extractor; ``shared_lstm`` must stay ``False`` and ``enable_critic_lstm`` ``True``.

    :param observation_space: a :class:`~edrd_sb3.sb3.central_state.CentralStateBox`
    :param action_space: action space
    :param lr_schedule: learning-rate schedule
    """

    def __init__(self, observation_space: spaces.Space, action_space: spaces.Space, lr_schedule: Schedule, **kwargs: Any):
        if kwargs.get("shared_lstm", False) or not kwargs.get("enable_critic_lstm", True):
            raise ValueError("A centralised critic needs an LSTM of its own: shared_lstm=False, enable_critic_lstm=True.")
        super().__init__(observation_space, action_space, lr_schedule, **_extractor_kwargs(observation_space, kwargs))
        assert self.lstm_critic is not None
        # sb3-contrib sizes the critic LSTM for the actor's features: rebuild it for the critic's,
        # and the optimiser over the new parameters.
        self.lstm_critic = nn.LSTM(
            self.vf_features_extractor.features_dim,
            self.lstm_critic.hidden_size,
            num_layers=self.lstm_critic.num_layers,
            **self.lstm_kwargs,
        ).to(self.device)
        self.optimizer = self.optimizer_class(self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)
