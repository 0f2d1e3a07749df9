"""Discriminators D_k(o, a) -> (0, 1): probability that an (observation, action) is the expert's.

One network per agent type (homogeneous agents share one, paper §4). Inputs are the observation
(normalised with the demonstrations' fixed statistics) concatenated with the one-hot (discrete)
or normalised (Box) action.
"""

from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import torch as th
from gymnasium import spaces
from torch import nn

from edrd_sb3.core.atomic import atomic_path

LOSSES = ("least_squares", "bce")


def action_features(actions: np.ndarray, action_space: spaces.Space) -> np.ndarray:
    """One-hot for Discrete/MultiDiscrete, raw floats for Box; shape ``(batch, action_dim)``."""
    actions = np.asarray(actions)
    if isinstance(action_space, spaces.Discrete):
        idx = actions.reshape(-1).astype(np.int64) - int(action_space.start)
        one_hot = np.zeros((len(idx), int(action_space.n)), dtype=np.float32)
        one_hot[np.arange(len(idx)), idx] = 1.0
        return one_hot
    if isinstance(action_space, spaces.MultiDiscrete):
        parts = [np.eye(int(n), dtype=np.float32)[actions[:, i].astype(np.int64)] for i, n in enumerate(action_space.nvec)]
        return np.concatenate(parts, axis=1)
    if isinstance(action_space, spaces.Box):
        return actions.reshape(len(actions), -1).astype(np.float32)
    raise TypeError(f"Unsupported action space {action_space} for the discriminator.")


def accuracies(d_agent: np.ndarray, d_expert: np.ndarray) -> Dict[str, float]:
    """How often D calls an agent pair an agent's (``D < 0.5``) and an expert pair the expert's (``D > 0.5``)."""
    return {
        "expert_accuracy": float(np.mean(np.asarray(d_expert) > 0.5)),
        "agent_accuracy": float(np.mean(np.asarray(d_agent) < 0.5)),
    }


def feature_statistics(features: np.ndarray, min_std: float) -> Dict[str, np.ndarray]:
    """Mean and std (floored at ``min_std``: DiscriminatorSet's ``min_feature_std``) of expert features, used to
    normalise every discriminator input."""
    return {"mean": features.mean(axis=0).astype(np.float32), "std": np.maximum(features.std(axis=0), min_std).astype(np.float32)}


class DiscriminatorSet:
    """
    The discriminators of one team (one network per agent type) and their optimiser.

    :param observation_space: per-agent observation space (a Box)
    :param action_space: per-agent action space
    :param expert_obs_by_type: expert observations of each agent type (index = type id), used for
        the fixed input normalisation
    :param expert_actions_by_type: the matching expert actions
    :param net_arch: hidden layer sizes
    :param learning_rate: Adam learning rate
    :param loss: ``"least_squares"`` (paper §4: expert -> 1, agent -> 0) or ``"bce"`` (eq. 15)
    :param max_grad_norm: gradient clipping
    :param grad_penalty: weight of an R1 gradient penalty on expert inputs (0: off). Without it,
        D saturates on small demonstration sets and the shares become ratios of tiny numbers.
    :param label_smoothing: train towards ``1 - label_smoothing`` on expert pairs and
        ``label_smoothing`` on agent pairs (0: the paper's 1 / 0). Keeps D off 0 and 1 when it
        separates the two sets easily, so the shares are not ratios of near-zero scores.
    :param min_feature_std: floor of the expert features' std in the input normalisation. A feature
        the demonstrations hold (nearly) constant gets this std, so an agent input 1 away from the
        expert's value is ``1 / min_feature_std`` standard deviations out (100 at the default): e.g. a
        teammate in a view cell where the expert never has one, or a marine off the narrow band the
        expert walks. D can then separate the two sets on that one feature. 1.0 caps it at one.
    :param device: torch device
    :param seed: seed of the initial weights (the global torch RNG is left untouched)
    """

    def __init__(
        self,
        observation_space: spaces.Box,
        action_space: spaces.Space,
        expert_obs_by_type: Sequence[np.ndarray],
        expert_actions_by_type: Sequence[np.ndarray],
        net_arch: Sequence[int] = (64, 64),
        learning_rate: float = 3e-4,
        loss: str = "least_squares",
        max_grad_norm: float = 1.0,
        grad_penalty: float = 10.0,
        label_smoothing: float = 0.0,
        min_feature_std: float = 1e-2,
        device: str = "cpu",
        seed: Optional[int] = None,
    ):
        if loss not in LOSSES:
            raise ValueError(f"Unknown discriminator loss {loss!r}; choose one of {LOSSES}.")
        if not isinstance(observation_space, spaces.Box):
            raise TypeError(f"The discriminator needs a Box observation space, got {observation_space}.")
        self.observation_space = observation_space
        self.action_space = action_space
        self.loss = loss
        self.max_grad_norm = max_grad_norm
        if grad_penalty < 0:
            raise ValueError(f"grad_penalty must be >= 0, got {grad_penalty}.")
        self.grad_penalty = float(grad_penalty)
        if not 0.0 <= label_smoothing < 0.5:
            raise ValueError(f"label_smoothing must be in [0, 0.5), got {label_smoothing}.")
        self.label_smoothing = float(label_smoothing)
        if not min_feature_std > 0:
            raise ValueError(f"min_feature_std must be > 0 (it divides the inputs), got {min_feature_std}; use 0.01 (the default) "
                             "or 1.0 to keep every input within one std of the expert's.")
        self.device = th.device(device)
        self.n_types = len(expert_obs_by_type)
        stats = [
            feature_statistics(self._raw_features(obs, act), min_feature_std)
            for obs, act in zip(expert_obs_by_type, expert_actions_by_type)
        ]
        self.mean = th.as_tensor(np.stack([s["mean"] for s in stats]), device=self.device)
        self.std = th.as_tensor(np.stack([s["std"] for s in stats]), device=self.device)
        in_dim = self.mean.shape[1]
        with th.random.fork_rng(devices=[]):
            if seed is not None:
                th.manual_seed(int(seed))
            self.networks = nn.ModuleList([self._make_network(in_dim, net_arch) for _ in range(self.n_types)]).to(self.device)
        self.optimizer = th.optim.Adam(self.networks.parameters(), lr=learning_rate)
        self._numpy_weights: Optional[List[List[Tuple[np.ndarray, np.ndarray]]]] = None

    @staticmethod
    def _make_network(in_dim: int, net_arch: Sequence[int]) -> nn.Module:
        layers: List[nn.Module] = []
        for size in net_arch:
            layers += [nn.Linear(in_dim, size), nn.Tanh()]
            in_dim = size
        layers.append(nn.Linear(in_dim, 1))
        return nn.Sequential(*layers)

    def _raw_features(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float32).reshape(len(obs), -1)
        return np.concatenate([obs, action_features(actions, self.action_space)], axis=1)

    def features(self, obs: np.ndarray, actions: np.ndarray, type_id: int) -> th.Tensor:
        """Normalised network input for agents of type ``type_id``."""
        raw = th.as_tensor(self._raw_features(obs, actions), device=self.device)
        return (raw - self.mean[type_id]) / self.std[type_id]

    def logits(self, obs: np.ndarray, actions: np.ndarray, type_id: int) -> th.Tensor:
        return self.networks[type_id](self.features(obs, actions, type_id)).squeeze(-1)

    def predict_proba(self, obs: np.ndarray, actions: np.ndarray, type_ids: np.ndarray) -> np.ndarray:
        """
        D for every row, routing each row to the network of its agent type. Shape ``(batch,)``.

        Runs on a numpy copy of the weights (refreshed after every training step or load): for a
        few dozen rows per env step this is several times faster than torch's per-op overhead.
        """
        if self._numpy_weights is None:
            self.refresh()
        raw = self._raw_features(obs, actions)
        if self.n_types == 1:
            return self._numpy_forward(raw, 0)
        type_ids = np.asarray(type_ids)
        out = np.empty(len(obs), dtype=np.float64)
        for type_id in range(self.n_types):
            rows = np.flatnonzero(type_ids == type_id)
            if len(rows):
                out[rows] = self._numpy_forward(raw[rows], type_id)
        return out

    def refresh(self) -> None:
        """Re-read the weights used by :meth:`predict_proba` (call after editing ``networks`` directly)."""
        self._numpy_weights = [
            [(layer.weight.detach().cpu().numpy().T, layer.bias.detach().cpu().numpy()) for layer in net if isinstance(layer, nn.Linear)]
            for net in self.networks
        ]
        self._numpy_mean = self.mean.cpu().numpy()
        self._numpy_std = self.std.cpu().numpy()

    def _numpy_forward(self, raw: np.ndarray, type_id: int) -> np.ndarray:
        x = (raw - self._numpy_mean[type_id]) / self._numpy_std[type_id]
        layers = self._numpy_weights[type_id]
        for weight, bias in layers[:-1]:
            x = np.tanh(x @ weight + bias)
        weight, bias = layers[-1]
        logits = (x @ weight + bias)[:, 0].astype(np.float64)
        return 0.5 * (1.0 + np.tanh(0.5 * logits))  # sigmoid without overflow warnings

    def train_step(
        self,
        type_id: int,
        agent_obs: np.ndarray,
        agent_actions: np.ndarray,
        expert_obs: np.ndarray,
        expert_actions: np.ndarray,
    ) -> Dict[str, float]:
        """One gradient step on a batch of agent and expert pairs; returns loss and accuracies."""
        network = self.networks[type_id]
        network.train()
        agent_logits = self.logits(agent_obs, agent_actions, type_id)
        expert_inputs = self.features(expert_obs, expert_actions, type_id).requires_grad_(self.grad_penalty > 0)
        expert_logits = network(expert_inputs).squeeze(-1)
        expert_target, agent_target = 1.0 - self.label_smoothing, self.label_smoothing
        if self.loss == "least_squares":
            d_agent, d_expert = th.sigmoid(agent_logits), th.sigmoid(expert_logits)
            loss = (d_expert - expert_target).pow(2).mean() + (d_agent - agent_target).pow(2).mean()
        else:
            bce = nn.functional.binary_cross_entropy_with_logits
            loss = bce(expert_logits, th.full_like(expert_logits, expert_target)) + bce(
                agent_logits, th.full_like(agent_logits, agent_target)
            )
        penalty = self._gradient_penalty(expert_inputs, expert_logits) if self.grad_penalty > 0 else th.zeros(())
        loss = loss + self.grad_penalty * penalty
        if not th.isfinite(loss):
            raise FloatingPointError(
                "The discriminator loss became NaN/inf: lower the discriminator learning rate, or check the "
                "agent observations for NaN/inf values."
            )
        self.optimizer.zero_grad()
        loss.backward()
        nn.utils.clip_grad_norm_(network.parameters(), self.max_grad_norm)
        self.optimizer.step()
        self._numpy_weights = None
        with th.no_grad():
            d_agent, d_expert = th.sigmoid(agent_logits).cpu().numpy(), th.sigmoid(expert_logits).cpu().numpy()
        return {
            "loss": float(loss.item()),
            "grad_penalty": float(penalty.item()),
            **accuracies(d_agent, d_expert),
            "d_expert": float(d_expert.mean()),
            "d_agent": float(d_agent.mean()),
        }

    @staticmethod
    def _gradient_penalty(inputs: th.Tensor, logits: th.Tensor) -> th.Tensor:
        """R1 penalty: mean squared norm of d logit / d input on expert pairs (keeps D from saturating)."""
        (grad,) = th.autograd.grad(logits.sum(), inputs, create_graph=True)
        return grad.pow(2).sum(dim=1).mean()

    def set_learning_rate(self, learning_rate: float) -> None:
        for group in self.optimizer.param_groups:
            group["lr"] = learning_rate

    # -- persistence -------------------------------------------------------------------------------
    def state_dict(self) -> Dict[str, object]:
        return {
            "networks": self.networks.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "mean": self.mean.cpu(),
            "std": self.std.cpu(),
            "loss": self.loss,
        }

    def load_state_dict(self, state: Dict[str, object]) -> None:
        if tuple(state["mean"].shape) != tuple(self.mean.shape):
            raise ValueError(
                f"Saved discriminator has inputs {tuple(state['mean'].shape)} (types x features), this one "
                f"{tuple(self.mean.shape)}: it was trained on another env or action space."
            )
        self.networks.load_state_dict(state["networks"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.mean = state["mean"].to(self.device)
        self.std = state["std"].to(self.device)
        self._numpy_weights = None

    def save(self, path: str, extra: Optional[Dict[str, object]] = None) -> None:
        """Save networks, optimiser and normalisation (and ``extra``) atomically (write, then rename)."""
        with atomic_path(path, suffix=".pt") as tmp:
            th.save({**self.state_dict(), "extra": dict(extra or {})}, tmp)

    def load(self, path: str) -> Dict[str, object]:
        """Restore a state saved by :meth:`save` (loaded with ``weights_only=True``); returns its ``extra``."""
        state = th.load(path, map_location=self.device, weights_only=True)
        self.load_state_dict(state)
        return dict(state.get("extra") or {})
