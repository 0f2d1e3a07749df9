"""``EDRDCallback``: trains the discriminator(s) on each rollout's pairs against the demonstrations."""

from collections import defaultdict
from typing import Dict, List, Optional

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from edrd_sb3.sb3.vec_env import find_wrapper
from edrd_sb3.sb3.reward_wrapper import EDRDRewardWrapper


class EDRDCallback(BaseCallback):
    """
    At the end of every rollout, train the discriminators of the model's
    :class:`~edrd_sb3.sb3.reward_wrapper.EDRDRewardWrapper` (found in the env chain) for ``n_updates``
    minibatch steps per agent type, on the rollout's agent pairs (label 0) vs expert pairs (label 1).
    Logs under ``edrd/``: ``loss``, ``expert_accuracy``, ``agent_accuracy``, ``d_expert``,
    ``d_agent``, ``share_entropy`` (``<name>/<type>`` when agents are heterogeneous).
    Works unchanged with PPO, A2C and sb3-contrib's RecurrentPPO.

    :param n_updates: discriminator steps per agent type per rollout
    :param batch_size: agent pairs and expert pairs per step (each)
    :param learning_rate: discriminator learning rate (``None``: keep the discriminator's own)
    :param train_every: train every that many rollouts (pairs accumulate in between)
    :param save_path: where to save the discriminator at the end of training (``None``: don't)
    :param load_path: discriminator state to restore before training (to resume a run)
    :param seed: seed of the minibatch sampling
    :param verbose: 1 to print a line per training round
    """

    def __init__(
        self,
        n_updates: int = 5,
        batch_size: int = 256,
        learning_rate: Optional[float] = None,
        train_every: int = 1,
        save_path: Optional[str] = None,
        load_path: Optional[str] = None,
        seed: Optional[int] = None,
        verbose: int = 0,
    ):
        super().__init__(verbose)
        if n_updates < 0 or batch_size < 1 or train_every < 1:
            raise ValueError("n_updates must be >= 0, batch_size >= 1 and train_every >= 1.")
        self.n_updates = n_updates
        self.batch_size = batch_size
        self.learning_rate = learning_rate
        self.train_every = train_every
        self.save_path = save_path
        self.load_path = load_path
        self.rng = np.random.default_rng(seed)
        self.wrapper: Optional[EDRDRewardWrapper] = None
        self.n_rollouts = 0
        self.last_metrics: Dict[str, float] = {}

    def _init_callback(self) -> None:
        self.wrapper = find_wrapper(self.training_env, EDRDRewardWrapper)
        if self.wrapper is None:
            raise ValueError(
                "EDRDCallback found no EDRDRewardWrapper in the model's env. Wrap the VecEnv before creating "
                "the model: venv = EDRDRewardWrapper(venv, demonstrations) (below VecNormalize, if any)."
            )
        if self.load_path is not None:
            self.wrapper.discriminator.load(self.load_path)
        if self.learning_rate is not None:
            self.wrapper.discriminator.set_learning_rate(self.learning_rate)

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        assert self.wrapper is not None
        self.n_rollouts += 1
        if not self.wrapper.uses_discriminator or self.n_rollouts % self.train_every:
            return
        metrics = self.train_discriminator()
        entropy = self.wrapper.pop_share_entropy()
        if entropy is not None:
            metrics["share_entropy"] = entropy
        for key, value in metrics.items():
            self.logger.record(f"edrd/{key}", value)
        self.last_metrics = metrics
        if self.verbose >= 1 and metrics:
            print("EDRD discriminator: " + ", ".join(f"{k}={v:.3f}" for k, v in sorted(metrics.items())))

    def train_discriminator(self) -> Dict[str, float]:
        """Run the updates on the stored pairs, clear them, return mean metrics."""
        wrapper = self.wrapper
        assert wrapper is not None
        pairs = wrapper.pairs
        per_type: List[Dict[str, float]] = []
        for type_id, type_name in enumerate(wrapper.type_names):
            agent_rows = pairs.rows_of_type(type_id)
            if len(agent_rows) == 0:
                continue
            expert = wrapper.expert_pairs(type_id)
            sums: Dict[str, float] = defaultdict(float)
            for _ in range(self.n_updates):
                a_idx = self.rng.choice(agent_rows, size=min(self.batch_size, len(agent_rows)), replace=False)
                e_idx = self.rng.integers(0, len(expert["obs"]), size=self.batch_size)
                batch = pairs.get(a_idx)
                step = wrapper.discriminator.train_step(
                    type_id, batch["obs"], batch["actions"], expert["obs"][e_idx], expert["actions"][e_idx]
                )
                for key, value in step.items():
                    sums[key] += value / self.n_updates
            if sums:
                per_type.append({**sums, "_type": type_name})
        pairs.clear()
        return self._merge(per_type)

    @staticmethod
    def _merge(per_type: List[Dict[str, float]]) -> Dict[str, float]:
        if not per_type:
            return {}
        keys = [k for k in per_type[0] if k != "_type"]
        merged = {k: float(np.mean([m[k] for m in per_type])) for k in keys}
        if len(per_type) > 1:
            for m in per_type:
                merged.update({f"{k}/{m['_type']}": float(m[k]) for k in keys})
        return merged

    def _on_training_end(self) -> None:
        if self.save_path is not None and self.wrapper is not None:
            self.save(self.save_path)

    def save(self, path: str) -> None:
        """Save the discriminator state (networks, optimiser, normalisation) to ``path``."""
        assert self.wrapper is not None, "The callback is not attached to a model yet."
        self.wrapper.discriminator.save(path)
