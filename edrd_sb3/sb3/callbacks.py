"""SB3 callbacks: ``EDRDCallback`` trains the reward model of the env's EDRD wrapper."""

import numbers
from typing import Any, Callable, Dict, Optional, Tuple, Union

from stable_baselines3.common.callbacks import BaseCallback

from edrd_sb3.core.reward_model import EDRDRewardModel
from edrd_sb3.sb3.internals import progress_remaining
from edrd_sb3.sb3.reward_wrapper import EDRDRewardWrapper
from edrd_sb3.sb3.vec_env import find_wrapper


def check_stop_rules(train_until: Any, max_accuracy: Any) -> Tuple[Optional[int], Optional[float]]:
    """``train_until`` as an int (a whole float such as ``2.5e6`` too) and ``max_accuracy`` as a float, or a
    ``ValueError`` that says what they may be."""
    if train_until is not None:
        if isinstance(train_until, bool) or not isinstance(train_until, numbers.Real) or train_until < 0 or train_until != int(train_until):
            raise ValueError(f"train_until must be a whole number of timesteps >= 0 or None (never stop), got {train_until!r}.")
        train_until = int(train_until)
    if max_accuracy is not None:
        if isinstance(max_accuracy, bool) or not isinstance(max_accuracy, numbers.Real) or not 0.5 < max_accuracy <= 1.0:
            raise ValueError(f"max_accuracy must be in (0.5, 1] (chance is 0.5) or None (always train), got {max_accuracy!r}.")
        max_accuracy = float(max_accuracy)
    return train_until, max_accuracy


class EDRDCallback(BaseCallback):
    """
    At the end of every rollout, train the reward model (the discriminators) of the model's
    :class:`~edrd_sb3.sb3.reward_wrapper.EDRDRewardWrapper` (found in the env chain) for
    ``n_updates`` minibatch steps per agent type, on the rollout's agent pairs (label 0) vs expert
    pairs (label 1). Logs under ``edrd/``: ``loss``, ``expert_accuracy``, ``agent_accuracy``,
    ``d_expert``, ``d_agent`` (``<name>/<type>`` when agents are heterogeneous), and what the rollout's shares were:
    ``share_entropy``, ``share_min``, ``share/<agent>`` and ``d_policy`` (the mean D they were computed from; still
    logged once ``train_until`` has frozen D). At every rollout start it moves the wrapper's imitation-bonus schedule
    to the run's progress (``bonus_decay``; logged as ``edrd/bonus_coef`` while a bonus is on).
    Works unchanged with PPO, A2C and sb3-contrib's RecurrentPPO.

    :param n_updates: discriminator steps per agent type per rollout
    :param batch_size: agent pairs and expert pairs per step (each)
    :param learning_rate: discriminator learning rate (``None``: keep the reward model's own), or a schedule of
        SB3's ``progress_remaining`` (1 -> 0), e.g. ``LinearSchedule(1e-3, 0, 1)``, applied before every training
        round and logged as ``edrd/learning_rate``
    :param train_every: train every that many rollouts (pairs accumulate in between)
    :param train_until: stop training the discriminators once the model has this many timesteps (``None``:
        never); from then on D, and so how the shares respond to the policy, stays as it was
    :param max_accuracy: skip a round's training while D already tells the rollout's pairs from the expert's with
        this accuracy (``None``: always train); D resumes training when the policy starts to fool it. Logs
        ``edrd/gate_accuracy`` and ``edrd/trained``. See :meth:`~edrd_sb3.core.reward_model.EDRDRewardModel.train`
    :param save_path: where to save the reward model at the end of training (``None``: don't)
    :param verbose: 1 to print a line per training round
    """

    def __init__(
        self,
        n_updates: int = 5,
        batch_size: int = 256,
        learning_rate: Union[None, float, Callable[[float], float]] = None,
        train_every: int = 1,
        train_until: Optional[int] = None,
        max_accuracy: Optional[float] = None,
        save_path: Optional[str] = None,
        verbose: int = 0,
    ):
        super().__init__(verbose)
        if n_updates < 0 or batch_size < 1 or train_every < 1:
            raise ValueError("n_updates must be >= 0, batch_size >= 1 and train_every >= 1.")
        train_until, max_accuracy = check_stop_rules(train_until, max_accuracy)
        self.n_updates = n_updates
        self.batch_size = batch_size
        self.learning_rate = learning_rate
        self.train_every = train_every
        self.train_until = train_until
        self.max_accuracy = max_accuracy
        self.save_path = save_path
        self.wrapper: Optional[EDRDRewardWrapper] = None
        self.reward_model: Optional[EDRDRewardModel] = None
        self.n_rollouts = 0
        self.last_metrics: Dict[str, float] = {}

    def _init_callback(self) -> None:
        wrapper = find_wrapper(self.training_env, EDRDRewardWrapper)
        if wrapper is None:
            raise ValueError(
                "EDRDCallback found no EDRDRewardWrapper in the model's env. Wrap the VecEnv before creating "
                "the model: venv = EDRDRewardWrapper(venv, demonstrations) (below VecNormalize, if any)."
            )
        self.wrapper = wrapper
        self.reward_model = wrapper.reward_model if wrapper.uses_discriminator else None
        if self.reward_model is not None and self.learning_rate is not None and not callable(self.learning_rate):
            self.reward_model.set_learning_rate(self.learning_rate)

    def state(self) -> Dict[str, Any]:
        """The rollout count (``train_every`` counts from it)."""
        return {"n_rollouts": self.n_rollouts}

    def load_state(self, state: Dict[str, Any]) -> None:
        self.n_rollouts = int(state["n_rollouts"])

    @property
    def frozen(self) -> bool:
        """The discriminators no longer train (``train_until`` reached)."""
        return self.train_until is not None and self.model.num_timesteps >= self.train_until

    def _on_rollout_start(self) -> None:
        assert self.wrapper is not None
        self.wrapper.set_progress(1.0 - progress_remaining(self.model))
        if self.reward_model is not None:
            self.reward_model.keep_pairs = not self.frozen  # a frozen D needs no pairs

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        self.n_rollouts += 1
        if self.reward_model is None or self.n_rollouts % self.train_every:
            return
        if self.frozen:
            self.reward_model.discard_pairs()  # the rollout that reached train_until
            metrics = {}
        else:
            learning_rate = None
            if callable(self.learning_rate):
                learning_rate = float(self.learning_rate(progress_remaining(self.model)))
                self.reward_model.set_learning_rate(learning_rate)
            metrics = self.reward_model.train(self.n_updates, self.batch_size, self.max_accuracy)
            if learning_rate is not None:
                metrics["learning_rate"] = learning_rate
        metrics.update(self.reward_model.pop_share_statistics())
        if self.wrapper is not None and self.wrapper.bonus_coef:
            metrics["bonus_coef"] = self.wrapper.bonus_coef_now
        for key, value in metrics.items():
            self.logger.record(f"edrd/{key}", value)
        self.last_metrics = metrics
        if self.verbose >= 1 and metrics:
            print("EDRD discriminator: " + ", ".join(f"{k}={v:.3f}" for k, v in sorted(metrics.items())))

    def _on_training_end(self) -> None:
        if self.save_path is not None and self.reward_model is not None:
            self.reward_model.save(self.save_path)
