"""Training sequences of fixed length for sb3-contrib's RecurrentPPO (the MAPPO reference's data chunks).

sb3-contrib's ``RecurrentRolloutBuffer`` cuts its training sequences at every episode start and pads
all sequences of a minibatch to the longest one. Where episodes are short and of varied length
(formation collisions early in training, SMAX battles) most of that compute is padding: 5-8 padded
steps per real one measured on formation-32-0.15. :class:`ChunkedSequencesMixin` cuts sequences every
``chunk_length`` steps instead, with the episode starts inside them (the policy resets its LSTM
states there, as sb3-contrib's policies already do for any start inside a sequence).

sb3-contrib's policies then run their LSTMs one step at a time over any sequence with an episode start inside;
:class:`SegmentedSequencesMixin` runs the training pass in one LSTM call instead, with the same outputs.
"""

from typing import Any, Tuple

import numpy as np
import torch as th
from sb3_contrib.common.recurrent.buffers import RecurrentDictRolloutBuffer, RecurrentRolloutBuffer
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from torch import nn

# the padded one-call layout runs (segments x longest segment) LSTM steps; past this many times the sequences' own
# steps (many short episodes beside a long one) the segments run as a packed sequence instead
MAX_SEGMENT_GROWTH = 2.0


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
    # mark the padding as episode starts (cut_padding): for SegmentedSequencesMixin's one call only; sb3-contrib's
    # own pass would run every sequence with such a start step by step
    cut_padding_starts: bool = False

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
        starts = self.pad_and_flatten(episode_starts[batch_inds])  # type: ignore[attr-defined]
        if self.cut_padding_starts:
            starts = cut_padding(starts, samples.mask, samples.lstm_states.pi[0].shape[1])
        return samples._replace(episode_starts=starts)


def cut_padding(episode_starts: th.Tensor, mask: th.Tensor, n_seq: int) -> th.Tensor:
    """
    ``episode_starts`` (flat, ``n_seq`` padded sequences) with each sequence's padding (``mask`` 0, at its end, as
    sb3-contrib pads) cut into pieces no longer than the longest real piece, each marked as an episode start.
    The padding's outputs are masked out of every loss, so this changes no real output or gradient; it keeps
    a partial sequence (a minibatch starts and ends inside rollout rows) from turning its padding into one
    piece as long as the sequence, which would make :func:`segmented_lstm_outputs` fall back to the loop.
    """
    starts = episode_starts.reshape(n_seq, -1) > 0.5
    real = mask.reshape(n_seq, -1) > 1e-8
    column = th.arange(starts.shape[1], device=starts.device)
    n_real = real.sum(dim=1, keepdim=True)
    if not bool(real.any()) or not th.equal(real, column < n_real):  # padding not only at the ends: leave as is
        return episode_starts
    begins = starts.clone()
    begins[:, 0] = True
    flat_begins = begins.reshape(-1)
    begin_index = th.nonzero(flat_begins).squeeze(1)
    position = th.arange(flat_begins.numel(), device=starts.device) - begin_index[th.cumsum(flat_begins.long(), 0) - 1]
    longest_real = int(position[real.reshape(-1)].max()) + 1
    padding_starts = ~real & ((column - n_real) % longest_real == 0)
    return (starts | padding_starts).to(episode_starts.dtype).reshape(episode_starts.shape)


class ChunkedRecurrentRolloutBuffer(ChunkedSequencesMixin, RecurrentRolloutBuffer):
    """sb3-contrib's ``RecurrentRolloutBuffer`` with :class:`ChunkedSequencesMixin`."""


class ChunkedRecurrentDictRolloutBuffer(ChunkedSequencesMixin, RecurrentDictRolloutBuffer):
    """sb3-contrib's ``RecurrentDictRolloutBuffer`` with :class:`ChunkedSequencesMixin`."""


def chunk_training_sequences(model: Any, chunk_length: int) -> None:
    """
    Give a RecurrentPPO model a rollout buffer that cuts its training sequences every ``chunk_length``
    steps (:class:`ChunkedSequencesMixin`; 0 keeps sb3-contrib's). The buffer is not saved with the
    model: call this again after ``RecurrentPPO.load``. Call it before ``learn``, not during a rollout; the
    padding of partial sequences is marked as episode starts for :class:`SegmentedSequencesMixin` policies only.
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
    buffer.cut_padding_starts = isinstance(model.policy, SegmentedSequencesMixin)


def segmented_lstm_outputs(
    features: th.Tensor,
    lstm_states: Tuple[th.Tensor, th.Tensor],
    episode_starts: th.Tensor,
    lstm: nn.LSTM,
    max_growth: float = MAX_SEGMENT_GROWTH,
) -> th.Tensor:
    """
    The outputs of sb3-contrib's ``_process_sequence`` (an LSTM over ``n_seq`` sequences whose states reset to
    zero at every episode start) in one LSTM call: each sequence is cut at its episode starts, the pieces run
    side by side, each padded at its end to the longest (padding after a piece cannot change its outputs), and
    the outputs are gathered back in sequence order. Where the padding would make that more than ``max_growth``
    times the sequences' own steps (many short episodes beside a long one), the pieces go in as a packed sequence
    instead (:func:`packed_lstm_outputs`: the LSTM runs only their real steps), where sb3-contrib would loop
    step by step.

    :param features: ``(n_seq * seq_len, input_size)``, sequence-major as sb3-contrib's buffers give them
    :param lstm_states: hidden and cell states at the sequences' first steps, each ``(n_layers, n_seq, hidden)``
    :param episode_starts: ``(n_seq * seq_len,)``, 1 where the states reset before the step
    :return: ``(n_seq * seq_len, hidden)``; the final states are not computed (the training pass drops them)
    """
    n_seq = lstm_states[0].shape[1]
    n_steps = features.shape[0]
    seq_len = n_steps // n_seq
    starts = episode_starts.reshape(-1) > 0.5
    piece_begins = starts.clone()
    piece_begins[::seq_len] = True  # every sequence begins a piece
    piece_of_step = th.cumsum(piece_begins.long(), 0) - 1
    begin = th.nonzero(piece_begins).squeeze(1)
    n_pieces = len(begin)
    position = th.arange(n_steps, device=features.device) - begin[piece_of_step]
    longest = int(position.max()) + 1
    padded = features.new_zeros((longest, n_pieces, lstm.input_size))
    padded[position, piece_of_step] = features
    # a piece that begins a sequence without an episode start carries the sequence's states; any other starts at zero
    carry = (~starts[begin]).to(features.dtype).view(1, n_pieces, 1)
    sequence = begin // seq_len
    states = (lstm_states[0][:, sequence] * carry, lstm_states[1][:, sequence] * carry)
    if n_pieces * longest > max_growth * n_steps:
        lengths = th.bincount(piece_of_step, minlength=n_pieces)
        outputs = packed_lstm_outputs(padded, lengths, states, lstm)
    else:
        outputs, _ = lstm(padded, states)
    return outputs[position, piece_of_step]


def packed_lstm_outputs(padded: th.Tensor, lengths: th.Tensor, states: Tuple[th.Tensor, th.Tensor], lstm: nn.LSTM) -> th.Tensor:
    """``lstm`` over ``padded`` ``(longest, n_pieces, input)`` as a packed sequence of the given lengths: the same
    outputs on the real steps (zeros after), computed for those steps only. ``states`` in the pieces' order."""
    packed = nn.utils.rnn.pack_padded_sequence(padded, lengths.cpu(), enforce_sorted=False)
    outputs, _ = lstm(packed, states)  # nn.LSTM puts the states in the packed order itself
    return nn.utils.rnn.pad_packed_sequence(outputs, total_length=padded.shape[0])[0]


class SegmentedSequencesMixin:
    """
    Policy mixin for sb3-contrib's recurrent policies: in ``evaluate_actions`` (PPO's training pass over a
    minibatch of sequences) each LSTM runs once over the sequences cut at their episode starts
    (:func:`segmented_lstm_outputs`) instead of one step at a time, which is what sb3-contrib does whenever an
    episode starts inside a sequence (whole rollout rows, ``chunk_length``). Same outputs and gradients;
    collecting rollouts and predicting (one step per call) are unchanged.
    """

    _training_pass = False

    def evaluate_actions(self, *args: Any, **kwargs: Any) -> Any:
        self._training_pass = True
        try:
            return super().evaluate_actions(*args, **kwargs)  # type: ignore[misc]
        finally:
            self._training_pass = False

    def _process_sequence(
        self, features: th.Tensor, lstm_states: Tuple[th.Tensor, th.Tensor], episode_starts: th.Tensor, lstm: nn.LSTM
    ) -> Tuple[th.Tensor, Any]:
        if self._training_pass and bool((episode_starts != 0).any()):
            return segmented_lstm_outputs(features, lstm_states, episode_starts, lstm), None  # final states: dropped
        return RecurrentActorCriticPolicy._process_sequence(features, lstm_states, episode_starts, lstm)
