"""Fixed-length training sequences for RecurrentPPO (edrd_sb3/sb3/recurrent.py, zoo key chunk_length)."""

import numpy as np
import pytest
import torch as th
from sb3_contrib import RecurrentPPO
from stable_baselines3.common.env_util import make_vec_env as make_gym_vec_env

from edrd_sb3.sb3.recurrent import ChunkedSequencesMixin, chunk_training_sequences


def fresh_rollout(chunk_length):
    """A RecurrentPPO model on CartPole (short episodes of varied length) and one rollout, never trained on."""
    model = RecurrentPPO("MlpLstmPolicy", make_gym_vec_env("CartPole-v1", n_envs=4, seed=0), n_steps=64, batch_size=64,
                         policy_kwargs=dict(lstm_hidden_size=16, net_arch=[16]), seed=0, device="cpu")
    chunk_training_sequences(model, chunk_length)
    model.train = lambda: None  # collect only: the buffer's values and log-probs are the current policy's
    model.learn(64 * 4)
    return model


def recompute(model, batch_size=64):
    """Per minibatch: (largest |recomputed - collected| log-prob and value, sequence length, episode starts inside)."""
    out = []
    for data in model.rollout_buffer.get(batch_size):
        with th.no_grad():
            values, log_prob, _ = model.policy.evaluate_actions(
                data.observations, data.actions.flatten(), data.lstm_states, data.episode_starts
            )
        mask = data.mask > 1e-8
        error = max((log_prob[mask] - data.old_log_prob[mask]).abs().max().item(),
                    (values.flatten()[mask] - data.old_values[mask]).abs().max().item())
        n_seq = data.lstm_states.pi[0].shape[1]
        length = data.mask.numel() // n_seq
        inside = data.episode_starts.reshape(n_seq, length)[:, 1:].sum().item()
        out.append((error, length, inside))
    return out


@pytest.mark.parametrize("chunk_length", [0, 8, 64])
def test_chunked_sequences_recompute_the_rollout_exactly(chunk_length):
    # each chunk starts from the LSTM states stored at its first step and resets at the episode starts
    # inside it, so the forward pass over the buffer is the rollout's own, step for step
    model = fresh_rollout(chunk_length)
    assert model.rollout_buffer.episode_starts.sum() > 8  # many short episodes in the rollout
    batches = recompute(model)
    assert max(error for error, _, _ in batches) < 1e-5
    if chunk_length:
        assert isinstance(model.rollout_buffer, ChunkedSequencesMixin)
        assert max(length for _, length, _ in batches) <= chunk_length
        assert sum(inside for _, _, inside in batches) > 0  # episodes start inside chunks (and are reset there)
    else:
        assert sum(inside for _, _, inside in batches) == 0  # sb3-contrib cuts at every episode start


def test_chunks_cut_the_padding():
    # sb3-contrib pads every sequence to the minibatch's longest; fixed chunks leave almost nothing to pad
    def padded_per_real(model):
        return np.mean([data.mask.numel() / data.mask.sum().item() for data in model.rollout_buffer.get(64)])

    stock, chunked = padded_per_real(fresh_rollout(0)), padded_per_real(fresh_rollout(8))
    assert chunked < 1.2 < stock, (chunked, stock)


def test_chunk_length_is_checked():
    model = fresh_rollout(0)
    with pytest.raises(ValueError, match="chunk_length must be >= 0"):
        chunk_training_sequences(model, -1)
    from stable_baselines3 import PPO

    ppo = PPO("MlpPolicy", make_gym_vec_env("CartPole-v1", n_envs=1), n_steps=16, batch_size=16, device="cpu")
    with pytest.raises(TypeError, match="recurrent rollout buffer"):
        chunk_training_sequences(ppo, 8)


def first_minibatch_gradient(chunk_length):
    """Gradient of a PPO-like loss on the first minibatch of a fresh rollout (same minibatch for every chunking)."""
    model = fresh_rollout(chunk_length)
    np.random.seed(0)
    data = next(iter(model.rollout_buffer.get(64)))
    values, log_prob, _ = model.policy.evaluate_actions(data.observations, data.actions.flatten(), data.lstm_states, data.episode_starts)
    mask = data.mask > 1e-8
    loss = (log_prob[mask] * data.advantages[mask]).mean() + (values.flatten()[mask] - data.returns[mask]).pow(2).mean()
    model.policy.zero_grad()
    loss.backward()
    return th.cat([p.grad.flatten() for p in model.policy.parameters() if p.grad is not None])


def test_whole_rollout_rows_give_the_episodes_gradients_and_short_chunks_truncate_them():
    # no gradient crosses an episode start (the states are multiplied by 0 there), so sequences of a whole
    # rollout row (chunk_length = n_steps, the zoo's "rollout") train exactly as sb3-contrib's episodes do
    episodes = first_minibatch_gradient(0)
    scale = episodes.abs().max()
    assert (first_minibatch_gradient(64) - episodes).abs().max() < 1e-5 * scale
    assert (first_minibatch_gradient(8) - episodes).abs().max() > 1e-3 * scale
