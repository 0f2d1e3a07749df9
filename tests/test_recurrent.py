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
        real = data.mask.reshape(n_seq, length)[:, 1:] > 1e-8  # not the starts cut_padding marks in the padding
        inside = data.episode_starts.reshape(n_seq, length)[:, 1:][real].sum().item()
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


def loop_outputs(features, states, starts, lstm):
    from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy

    return RecurrentActorCriticPolicy._process_sequence(features, states, starts, lstm)[0]


@pytest.mark.parametrize("max_growth", [2.0, 0.0], ids=["padded", "packed"])
@pytest.mark.parametrize("n_layers", [1, 2])
def test_one_lstm_call_over_the_segments_gives_sb3_contribs_outputs_and_gradients(n_layers, max_growth):
    from edrd_sb3.sb3.recurrent import segmented_lstm_outputs

    th.manual_seed(0)
    n_seq, seq_len, size, hidden = 5, 12, 7, 6
    lstm = th.nn.LSTM(size, hidden, num_layers=n_layers)
    starts = th.zeros(n_seq, seq_len)
    starts[0, 0] = starts[1, 4] = starts[1, 9] = starts[3, 0] = starts[3, 1] = starts[4, 11] = 1  # first, middle, last steps
    states = (th.randn(n_layers, n_seq, hidden), th.randn(n_layers, n_seq, hidden))
    results = []
    for one_call in (False, True):
        features = th.randn(n_seq * seq_len, size, generator=th.Generator().manual_seed(1), requires_grad=True)
        lstm.zero_grad()
        if one_call:
            outputs = segmented_lstm_outputs(features, states, starts.flatten(), lstm, max_growth=max_growth)
        else:
            outputs = loop_outputs(features, states, starts.flatten(), lstm)
        (outputs * th.arange(outputs.numel()).reshape(outputs.shape).sin()).sum().backward()
        results.append((outputs.detach(), features.grad, [p.grad.clone() for p in lstm.parameters()]))
    (loop, loop_grad, loop_params), (one_call, grad, params) = results
    assert one_call.shape == loop.shape == (n_seq * seq_len, hidden)
    th.testing.assert_close(one_call, loop, atol=1e-6, rtol=1e-5)
    th.testing.assert_close(grad, loop_grad, atol=1e-6, rtol=1e-5)
    for p, q in zip(params, loop_params):
        th.testing.assert_close(p, q, atol=1e-6, rtol=1e-5)


def test_many_short_episodes_beside_a_long_one_run_as_a_packed_sequence(monkeypatch):
    from edrd_sb3.sb3 import recurrent

    packed = []
    original = recurrent.packed_lstm_outputs
    monkeypatch.setattr(recurrent, "packed_lstm_outputs", lambda *args: packed.append(args[1].tolist()) or original(*args))
    lstm = th.nn.LSTM(3, 4)
    states = (th.randn(1, 2, 4), th.randn(1, 2, 4))
    starts = th.zeros(2, 10)
    starts[0, ::2] = 1  # five pieces of 2 steps beside a piece of 10: 6 x 10 padded steps for 20
    features = th.randn(20, 3)
    outputs = recurrent.segmented_lstm_outputs(features, states, starts.flatten(), lstm)
    assert packed == [[2, 2, 2, 2, 2, 10]]  # the LSTM runs the pieces' own steps
    th.testing.assert_close(outputs, loop_outputs(features, states, starts.flatten(), lstm), atol=1e-6, rtol=1e-5)
    recurrent.segmented_lstm_outputs(features, states, starts.flatten(), lstm, max_growth=3.0)
    assert len(packed) == 1  # within the growth allowed: padded, no packing


def masked_rollout(chunk_length, one_call):
    """``fresh_rollout`` with edrd_sb3's recurrent policy; ``one_call=False`` makes it train as sb3-contrib's does."""
    from edrd_sb3.sb3 import recurrent
    from edrd_sb3.sb3.action_mask import MaskedRecurrentActorCriticPolicy

    model = RecurrentPPO(MaskedRecurrentActorCriticPolicy, make_gym_vec_env("CartPole-v1", n_envs=4, seed=0), n_steps=64,
                         batch_size=64, policy_kwargs=dict(lstm_hidden_size=16, net_arch=[16]), seed=0, device="cpu")
    chunk_training_sequences(model, chunk_length)
    model.train = lambda: None
    model.learn(64 * 4)
    if not one_call:
        model.policy._process_sequence = lambda *args: recurrent.RecurrentActorCriticPolicy._process_sequence(*args)
    return model


def test_edrd_recurrent_policies_train_on_the_same_gradients_as_sb3_contrib_in_fewer_lstm_calls(monkeypatch):
    from edrd_sb3.sb3 import recurrent

    calls = {"one_call": 0}
    original = recurrent.segmented_lstm_outputs

    def counted(*args, **kwargs):
        out = original(*args, **kwargs)
        calls["one_call"] += out is not None
        return out

    monkeypatch.setattr(recurrent, "segmented_lstm_outputs", counted)
    gradients = {}
    for one_call in (True, False):
        model = masked_rollout(64, one_call)
        assert max(error for error, _, _ in recompute(model)) < 1e-5  # the rollout's own values and log-probs
        np.random.seed(0)
        data = next(iter(model.rollout_buffer.get(64)))
        values, log_prob, _ = model.policy.evaluate_actions(data.observations, data.actions.flatten(), data.lstm_states,
                                                            data.episode_starts)
        mask = data.mask > 1e-8
        loss = (log_prob[mask] * data.advantages[mask]).mean() + (values.flatten()[mask] - data.returns[mask]).pow(2).mean()
        model.policy.zero_grad()
        loss.backward()
        gradients[one_call] = th.cat([p.grad.flatten() for p in model.policy.parameters() if p.grad is not None])
        if one_call:
            assert calls["one_call"] > 0  # whole rollout rows hold episode starts: the one-call layout ran
    scale = gradients[False].abs().max()
    assert (gradients[True] - gradients[False]).abs().max() < 1e-5 * scale


def test_the_padding_of_partial_rows_is_cut_into_pieces_no_longer_than_the_real_ones():
    from edrd_sb3.sb3.recurrent import cut_padding

    # sequence 0: six real steps, episodes of 3 and 3; sequence 1: two real steps, then four of padding
    starts = th.tensor([[1, 0, 0, 1, 0, 0], [1, 0, 0, 0, 0, 0]], dtype=th.float32).flatten()
    mask = th.tensor([[1, 1, 1, 1, 1, 1], [1, 1, 0, 0, 0, 0]], dtype=th.float32).flatten()
    cut = cut_padding(starts, mask, n_seq=2)
    assert cut.reshape(2, 6).tolist() == [[1, 0, 0, 1, 0, 0], [1, 0, 1, 0, 0, 1]]  # real starts kept, padding in 3s
    holes = th.tensor([[1, 0, 1, 1, 1, 1], [1, 1, 1, 1, 1, 1]], dtype=th.float32).flatten()
    assert th.equal(cut_padding(starts, holes, n_seq=2), starts)  # not sb3-contrib's end padding: left alone


def test_the_padding_is_cut_for_the_one_call_pass_only():
    # sb3-contrib's own policy runs any sequence with a start inside step by step: padding starts would slow it down
    def padding_starts(model):
        return sum(int(data.episode_starts[data.mask <= 1e-8].sum().item()) for data in model.rollout_buffer.get(64))

    assert padding_starts(fresh_rollout(64)) == 0  # stock MlpLstmPolicy
    assert padding_starts(masked_rollout(64, one_call=True)) > 0  # SegmentedSequencesMixin


def test_whole_rows_of_a_minibatch_that_starts_inside_a_row_still_run_in_one_call(monkeypatch):
    # sb3-contrib's minibatches start at a random step, so their first and last rows are partial and padded to the
    # row length; without cut_padding that padding made one piece as long as a row, and the layout fell back
    from edrd_sb3.sb3 import recurrent

    layouts = []
    original, original_packed = recurrent.segmented_lstm_outputs, recurrent.packed_lstm_outputs

    def recorded(*args, **kwargs):
        layouts.append("padded")
        return original(*args, **kwargs)

    def packed(*args):
        layouts[-1] = "packed"
        return original_packed(*args)

    monkeypatch.setattr(recurrent, "segmented_lstm_outputs", recorded)
    monkeypatch.setattr(recurrent, "packed_lstm_outputs", packed)
    model = masked_rollout(64, one_call=True)
    model.policy.set_training_mode(False)
    assert max(error for error, _, _ in recompute(model)) < 1e-5
    assert layouts and set(layouts) == {"padded"}, layouts
    monkeypatch.setattr(recurrent, "cut_padding", lambda starts, mask, n_seq: starts)
    layouts.clear()
    assert max(error for error, _, _ in recompute(model)) < 1e-5
    assert "packed" in layouts  # the partial rows' padding is what made the padded layout too long
