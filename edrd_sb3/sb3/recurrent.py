"""Training sequences of fixed length for sb3-contrib's RecurrentPPO (the MAPPO reference's data chunks).

sb3-contrib's ``RecurrentRolloutBuffer`` cuts its training sequences at every episode start and pads
all sequences of a minibatch to the longest one. Where episodes are short and of varied length
(formation collisions early in training, SMAX battles) most of that compute is padding: 5-8 padded
steps per real one measured on formation-32-0.15. :class:`ChunkedSequencesMixin` cuts sequences every
``chunk_length`` steps instead, with the episode starts inside them (the policy resets its LSTM
states there, as sb3-contrib's policies already do for any start inside a sequence).
"""

from typing import Any

import numpy as np
from sb3_contrib.common.recurrent.buffers import RecurrentDictRolloutBuffer, RecurrentRolloutBuffer


class ChunkedSequencesMixin:
    """
    Train on sequences of ``chunk_length`` consecutive steps of one env copy, episode boundaries inside
    them (the LSTM states are reset there), as the MAPPO reference code does (``data_chunk_length``).
    sb3-contrib cuts its sequences at every episode start and pads all sequences of a minibatch to the
    longest: where episodes are short and their lengths vary, most of that compute is padding. Each
    chunk starts from the LSTM states stored at its first step, so the forward pass is the rollout's
    own (values and log-probabilities as collected); gradients flow back ``chunk_length`` steps at most.
    """

    chunk_length: int = 0  # 0: sb3-contrib's sequences (episodes, cut at rollout and minibatch ends)

    def _get_samples(self, batch_inds: np.ndarray, env_change: np.ndarray, *args: Any, **kwargs: Any) -> Any:
        if self.chunk_length <= 0:
            return super()._get_samples(batch_inds, env_change, *args, **kwargs)  # type: ignore[misc]
        # flat index = env * n_steps + step (swap_and_flatten): a chunk starts where step % chunk_length == 0
        step = (np.arange(env_change.shape[0]) % self.buffer_size).reshape(env_change.shape)
        chunk_starts = np.logical_or(env_change, step % self.chunk_length == 0).astype(env_change.dtype)
        episode_starts = self.episode_starts
        self.episode_starts = np.zeros_like(episode_starts)  # sequences are cut at chunk starts only ...
        try:
            samples = super()._get_samples(batch_inds, chunk_starts, *args, **kwargs)  # type: ignore[misc]
        finally:
            self.episode_starts = episode_starts
        # ... and the policy resets the LSTM states at the episode starts inside them
        return samples._replace(episode_starts=self.pad_and_flatten(episode_starts[batch_inds]))  # type: ignore[attr-defined]


class ChunkedRecurrentRolloutBuffer(ChunkedSequencesMixin, RecurrentRolloutBuffer):
    """sb3-contrib's ``RecurrentRolloutBuffer`` with :class:`ChunkedSequencesMixin`."""


class ChunkedRecurrentDictRolloutBuffer(ChunkedSequencesMixin, RecurrentDictRolloutBuffer):
    """sb3-contrib's ``RecurrentDictRolloutBuffer`` with :class:`ChunkedSequencesMixin`."""


def chunk_training_sequences(model: Any, chunk_length: int) -> None:
    """
    Give a RecurrentPPO model a rollout buffer that cuts its training sequences every ``chunk_length``
    steps (:class:`ChunkedSequencesMixin`; 0 keeps sb3-contrib's). The buffer is not saved with the
    model: call this again after ``RecurrentPPO.load``. Call it before ``learn``, not during a rollout.
    """
    if chunk_length < 0:
        raise ValueError(f"chunk_length must be >= 0, got {chunk_length}.")
    buffer = model.rollout_buffer
    if not isinstance(buffer, (RecurrentRolloutBuffer, RecurrentDictRolloutBuffer)):
        raise TypeError(f"chunk_length needs RecurrentPPO's recurrent rollout buffer, got {type(buffer).__name__}.")
    if chunk_length == 0 and not isinstance(buffer, ChunkedSequencesMixin):
        return
    if not isinstance(buffer, ChunkedSequencesMixin):
        chunked = ChunkedRecurrentDictRolloutBuffer if isinstance(buffer, RecurrentDictRolloutBuffer) else ChunkedRecurrentRolloutBuffer
        buffer = chunked(
            buffer.buffer_size,
            buffer.observation_space,
            buffer.action_space,
            buffer.hidden_state_shape,
            buffer.device,
            gae_lambda=buffer.gae_lambda,
            gamma=buffer.gamma,
            n_envs=buffer.n_envs,
        )
        model.rollout_buffer = buffer
    buffer.chunk_length = int(chunk_length)
