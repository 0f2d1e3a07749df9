"""Behaviour-cloning warm start: fit the shared policy to the expert's actions before RL.

Every agent's (observation, action) pair of every demonstration is one training example for the
one shared policy. The policy is trained through ``model.policy`` by maximising the log-probability
of the expert action; the value function is left alone. When the model trains behind a
``VecNormalize``, the same normalisation is applied here: the running observation statistics are
first seeded with the demonstrations' observations (so BC and the first RL rollouts see the same
inputs), then frozen for the duration of the cloning. :class:`CriticWarmupCallback` then lets RL
train only the value function for a while, so the first advantages are not noise.

A centralised-critic model (MAPPO, see :mod:`edrd_sb3.sb3.central_state`) is cloned from the same
local observations: they are padded with zeros to the model's observation size, only the local
part of the statistics is seeded, and the actor reads only the local part. With an action mask in
the observation (:mod:`edrd_sb3.envs.action_mask`) the demonstrations' recorded masks are put back
(all actions legal where they have none), so the cloned log-probabilities are the masked ones.
"""

from dataclasses import dataclass
from typing import Dict, List, Optional

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3.data.demonstrations import Demonstrations
from edrd_sb3.envs.action_mask import unmasked_space, with_action_mask
from edrd_sb3.sb3.central_state import local_observation_space, pad_local_obs
from edrd_sb3.sb3.internals import critic_modules, is_recurrent, lstm_state_shape


@dataclass
class BCResult:
    """What :func:`behavior_clone` measured.

    :param epochs: epochs run
    :param n_train: training pairs
    :param n_val: held-out pairs (from held-out episodes)
    :param train_loss: mean negative log-likelihood of the last epoch
    :param val_accuracy: share of held-out pairs where the policy's most likely action is the
        expert's (discrete actions; ``None`` for Box actions)
    :param val_error: mean absolute error of the deterministic action on held-out pairs (Box actions)
    :param val_accuracy_before: held-out accuracy before cloning
    """

    epochs: int
    n_train: int
    n_val: int
    train_loss: float
    val_accuracy: Optional[float]
    val_error: Optional[float]
    val_accuracy_before: Optional[float]

    def summary(self) -> str:
        if self.n_val == 0:
            held = "no held-out episode"
        elif self.val_accuracy is not None:
            held = f"held-out action accuracy {self.val_accuracy_before:.3f} -> {self.val_accuracy:.3f}"
        else:
            held = f"held-out action error {self.val_error:.3f}"
        return f"BC: {self.epochs} epochs on {self.n_train} pairs, NLL {self.train_loss:.3f}, {held} ({self.n_val} pairs)"


def split_by_episode(demos: Demonstrations, val_fraction: float, seed: int = 0) -> Dict[str, np.ndarray]:
    """
    Row masks ``train``/``val``: whole episodes are held out, so held-out pairs are unseen situations.

    With too few episodes for ``val_fraction`` of them to round to one, a single episode is held out
    only if it holds at most ``val_fraction`` of the rows (e.g. the short tail of a collection), else
    none: holding out one of two episodes would take half the demonstrations, or nearly all of them,
    from the cloning.
    """
    episodes, lengths = np.unique(demos.episode, return_counts=True)
    rng = np.random.default_rng(seed)
    n_val = int(round(val_fraction * len(episodes)))
    if val_fraction <= 0 or len(episodes) < 2:
        val_episodes = episodes[:0]
    elif n_val >= 1:
        val_episodes = rng.choice(episodes, size=min(n_val, len(episodes) - 1), replace=False)
    else:
        small = episodes[lengths <= val_fraction * len(demos.episode)]
        val_episodes = rng.choice(small, size=1) if len(small) else small
    val = np.isin(demos.episode, val_episodes)
    return {"train": ~val, "val": val}


def seed_normalization(vec_normalize: VecNormalize, demos: Demonstrations) -> None:
    """Fold the demonstrations' observations into ``vec_normalize``'s running observation statistics.
    With longer statistics (a central state after the local observation), only the local part moves:
    the rest is updated with its own mean and variance."""
    if not vec_normalize.norm_obs:
        return
    obs = demos.obs.reshape(-1, *demos.obs.shape[2:]).astype(np.float64)
    rms = vec_normalize.obs_rms
    if rms.mean.shape == obs.shape[1:]:
        rms.update(obs)
        return
    local = obs.shape[1]
    mean, var = rms.mean.copy(), rms.var.copy()
    mean[:local], var[:local] = obs.mean(axis=0), obs.var(axis=0)
    rms.update_from_moments(mean, var, len(obs))


def action_distribution(model: BaseAlgorithm, obs: th.Tensor):
    """The policy's action distribution for a batch of observations (recurrent: one fresh step each)."""
    policy = model.policy
    if is_recurrent(policy):
        n_layers, _, hidden = lstm_state_shape(policy)
        zeros = th.zeros(n_layers, len(obs), hidden, device=obs.device)
        starts = th.ones(len(obs), device=obs.device)
        distribution, _ = policy.get_distribution(obs, (zeros, zeros), starts)
        return distribution
    return policy.get_distribution(obs)


def _score(model: BaseAlgorithm, obs: np.ndarray, actions: np.ndarray, batch_size: int = 4096) -> float:
    """Accuracy (discrete) or mean absolute error (Box) of the deterministic action."""
    if len(obs) == 0:
        return float("nan")
    discrete = isinstance(model.action_space, (spaces.Discrete, spaces.MultiDiscrete))
    total = 0.0
    model.policy.set_training_mode(False)
    with th.no_grad():
        for start in range(0, len(obs), batch_size):
            obs_t = th.as_tensor(obs[start : start + batch_size], device=model.device)
            predicted = action_distribution(model, obs_t).get_actions(deterministic=True).cpu().numpy()
            expert = actions[start : start + batch_size].reshape(predicted.shape)
            if discrete:
                total += float((predicted == expert).reshape(len(predicted), -1).all(axis=1).sum())
            else:
                total += float(np.abs(predicted - expert).reshape(len(predicted), -1).mean(axis=1).sum())
    return total / len(obs)


def behavior_clone(
    model: BaseAlgorithm,
    demos: Demonstrations,
    epochs: int,
    batch_size: int = 256,
    learning_rate: float = 1e-3,
    val_fraction: float = 0.1,
    vec_normalize: Optional[VecNormalize] = None,
    seed: int = 0,
    verbose: int = 0,
) -> BCResult:
    """
    Clone the expert into ``model.policy`` (PPO, A2C or RecurrentPPO with fresh LSTM states).

    :param model: the SB3 model whose shared policy is trained (in place)
    :param demos: the demonstrations; every agent's pair is one example
    :param epochs: passes over the training pairs (0: only measure)
    :param batch_size: pairs per gradient step
    :param learning_rate: Adam learning rate of the cloning (a separate optimiser: the model's own
        optimiser state is left untouched)
    :param val_fraction: fraction of episodes held out to measure action accuracy
    :param vec_normalize: the model's ``VecNormalize``, if any: its observation statistics are seeded
        with the demonstrations and used to normalise them
    :param seed: seed of the split and of the minibatch order
    :param verbose: 1 to print the held-out accuracy every tenth of the epochs
    :return: what was measured
    """
    if epochs < 0 or batch_size < 1 or not 0.0 <= val_fraction < 1.0:
        raise ValueError("epochs must be >= 0, batch_size >= 1 and val_fraction in [0, 1).")
    local_space = local_observation_space(model.observation_space)
    local_shape = unmasked_space(local_space).shape
    if demos.obs.shape[2:] != local_shape:
        raise ValueError(f"The demonstrations observe {demos.obs.shape[2:]} per agent but the model {local_shape}.")
    split = split_by_episode(demos, val_fraction, seed)
    train, val = demos.pairs_of_agents(rows=split["train"]), demos.pairs_of_agents(rows=split["val"])
    for part in (train, val):
        local = with_action_mask(part["obs"].astype(np.float32), part.pop("action_masks", None), local_space)
        part["obs"] = pad_local_obs(local, model.observation_space)
    if vec_normalize is not None:
        seed_normalization(vec_normalize, demos)
        train["obs"] = vec_normalize.normalize_obs(train["obs"]).astype(np.float32)
        val["obs"] = vec_normalize.normalize_obs(val["obs"]).astype(np.float32)
    discrete = isinstance(model.action_space, (spaces.Discrete, spaces.MultiDiscrete))
    before = _score(model, val["obs"], val["actions"]) if discrete and len(val["obs"]) else None
    policy = model.policy
    optimizer = th.optim.Adam(policy.parameters(), lr=learning_rate)
    rng = np.random.default_rng(seed)
    obs_all = th.as_tensor(train["obs"], device=model.device)
    act_all = th.as_tensor(train["actions"], device=model.device)
    if not discrete:
        act_all = act_all.float()
    loss_value = float("nan")
    for epoch in range(epochs):
        policy.set_training_mode(True)
        order = th.as_tensor(rng.permutation(len(obs_all)), device=model.device)
        losses = []
        for start in range(0, len(order), batch_size):
            idx = order[start : start + batch_size]
            log_prob = action_distribution(model, obs_all[idx]).log_prob(act_all[idx])
            loss = -log_prob.mean()
            optimizer.zero_grad()
            loss.backward()
            th.nn.utils.clip_grad_norm_(policy.parameters(), 10.0)
            optimizer.step()
            losses.append(float(loss.item()))
        loss_value = float(np.mean(losses))
        if verbose >= 1 and len(val["obs"]) and (epoch + 1) % max(1, epochs // 10) == 0:
            print(f"BC epoch {epoch + 1}/{epochs}: NLL {loss_value:.3f}, held-out score {_score(model, val['obs'], val['actions']):.3f}")
    policy.set_training_mode(False)
    score = _score(model, val["obs"], val["actions"]) if len(val["obs"]) else None
    return BCResult(
        epochs=epochs,
        n_train=len(train["obs"]),
        n_val=len(val["obs"]),
        train_loss=loss_value,
        val_accuracy=score if discrete else None,
        val_error=None if discrete else score,
        val_accuracy_before=before,
    )


class CriticWarmupCallback(BaseCallback):
    """
    Train only the value function for the first ``warmup_steps`` timesteps, then everything.

    After behaviour cloning the policy is good but the value function is untrained, so the first
    advantages are mostly noise and PPO's first updates move the cloned policy at random. During
    the warm-up every policy parameter that is not part of the critic has ``requires_grad=False``
    (Adam skips it); the rollout that reaches ``warmup_steps`` already trains the whole model.

    :param warmup_steps: timesteps (as SB3 counts them) of value-only training; 0 disables it
    :param verbose: 1 to print when the policy is released
    """

    def __init__(self, warmup_steps: int, verbose: int = 0):
        super().__init__(verbose)
        if warmup_steps < 0:
            raise ValueError(f"warmup_steps must be >= 0, got {warmup_steps}.")
        self.warmup_steps = warmup_steps
        self._frozen: List[th.nn.Parameter] = []

    def _on_training_start(self) -> None:
        if self.num_timesteps >= self.warmup_steps:
            return
        critic = {id(p) for module in critic_modules(self.model.policy) for p in module.parameters()}
        self._frozen = [p for p in self.model.policy.parameters() if p.requires_grad and id(p) not in critic]
        for param in self._frozen:
            param.requires_grad_(False)

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        if self._frozen and self.num_timesteps > self.warmup_steps:
            self.release()

    def _on_training_end(self) -> None:
        self.release()

    def release(self) -> None:
        """Make the policy trainable again (also when training stops during the warm-up)."""
        for param in self._frozen:
            param.requires_grad_(True)
        if self._frozen and self.verbose >= 1:
            print(f"Value warm-up done at {self.num_timesteps} timesteps; training the policy too.")
        self._frozen = []
