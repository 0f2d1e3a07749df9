"""Property tests of the decomposition math: shares sum to 1, rewards sum to R, signs behave."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from edrd_sb3.core.decomposition import (
    blame_scores,
    decompose_rewards,
    expert_scores,
    imitation_rewards,
    mix_with_uniform,
    normalize_weights,
    reward_shares,
    share_entropy,
)

probabilities = st.floats(0.0, 1.0, allow_nan=False)
team_rewards_st = st.floats(-100.0, 100.0, allow_nan=False)


def teams(n_teams=st.integers(1, 6), n_agents=st.integers(1, 5)):
    return st.tuples(n_teams, n_agents).flatmap(
        lambda s: st.tuples(arrays(np.float64, s, elements=probabilities), arrays(np.float64, s[:1], elements=team_rewards_st))
    )


@settings(max_examples=200, deadline=None)
@given(teams(), st.booleans())
def test_rewards_of_a_team_sum_to_its_team_reward(case, sign_aware):
    d, team_r = case
    shares = reward_shares(d, team_r, sign_aware=sign_aware)
    np.testing.assert_allclose(shares.sum(axis=1), 1.0, rtol=1e-9)
    assert (shares >= 0).all()
    rewards = decompose_rewards(d, team_r, sign_aware=sign_aware, bonus_coef=0.0)
    np.testing.assert_allclose(rewards.sum(axis=1), team_r, rtol=1e-9, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(teams(n_agents=st.integers(2, 5)), st.integers(0, 4), st.floats(0.01, 0.3))
def test_more_expert_like_means_more_reward_for_both_signs(case, agent, delta):
    d, team_r = case
    agent = agent % d.shape[1]
    d = np.clip(d, 0.05, 0.6)
    raised = d.copy()
    raised[:, agent] += delta
    before = decompose_rewards(d, team_r, sign_aware=True, bonus_coef=0.0)[:, agent]
    after = decompose_rewards(raised, team_r, sign_aware=True, bonus_coef=0.0)[:, agent]
    # A larger D never lowers the agent's reward: a larger share of a gain, a smaller share of a penalty.
    assert (after >= before - 1e-9).all()


def test_sign_aware_gives_the_penalty_to_the_least_expert_like_agent():
    d = np.array([[0.9, 0.5, 0.1]])
    penalty = decompose_rewards(d, np.array([-3.0]), sign_aware=True, bonus_coef=0.0)[0]
    assert np.argmin(penalty) == 2 and np.argmax(penalty) == 0
    gain = decompose_rewards(d, np.array([3.0]), sign_aware=True, bonus_coef=0.0)[0]
    assert np.argmax(gain) == 0


def test_literal_mode_is_paper_eq_20():
    d = np.array([[0.9, 0.5, 0.1], [0.3, 0.3, 0.7]])
    team_r = np.array([-3.0, 2.0])
    d_paper = 1.0 - d  # the paper's D is the probability of being the agent
    eq20 = np.log(d_paper) / np.log(d_paper).sum(axis=1, keepdims=True) * team_r[:, None]
    np.testing.assert_allclose(decompose_rewards(d, team_r, sign_aware=False, bonus_coef=0.0), eq20)
    # The trap the sign-aware default avoids: literally, the most expert-like agent pays most.
    assert np.argmin(decompose_rewards(d, team_r, sign_aware=False, bonus_coef=0.0)[0]) == 0


def test_edge_cases():
    # every zeta = 0 (D clipped to ~0) -> uniform
    np.testing.assert_allclose(normalize_weights(np.zeros((1, 4))), 0.25)
    # D at the borders stays finite
    assert np.isfinite(expert_scores(np.array([0.0, 1.0]))).all()
    assert np.isfinite(blame_scores(np.array([0.0, 1.0]))).all()
    # a team of one gets R
    np.testing.assert_allclose(decompose_rewards(np.array([[0.3]]), np.array([-5.0]), sign_aware=True, bonus_coef=0.0), [[-5.0]])
    # zero team reward -> zero rewards
    np.testing.assert_allclose(decompose_rewards(np.array([[0.3, 0.9]]), np.array([0.0]), sign_aware=True, bonus_coef=0.0), 0.0)


@settings(max_examples=100, deadline=None)
@given(teams(n_agents=st.integers(2, 5)), st.data())
def test_inactive_agents_get_nothing_and_the_rest_still_sum_to_r(case, data):
    d, team_r = case
    active = data.draw(arrays(bool, d.shape))
    rewards = decompose_rewards(d, team_r, sign_aware=True, bonus_coef=0.0, active=active)
    assert (rewards[~active] == 0).all()
    has_active = active.any(axis=1)
    np.testing.assert_allclose(rewards.sum(axis=1)[has_active], team_r[has_active], atol=1e-9)
    np.testing.assert_allclose(rewards.sum(axis=1)[~has_active], 0.0)


def test_bonus_adds_the_expert_score_and_gail_ignores_r():
    d = np.array([[0.2, 0.8]])
    base = decompose_rewards(d, np.array([1.0]), sign_aware=True, bonus_coef=0.0)
    with_bonus = decompose_rewards(d, np.array([1.0]), sign_aware=True, bonus_coef=0.5)
    np.testing.assert_allclose(with_bonus - base, 0.5 * expert_scores(d))
    np.testing.assert_allclose(imitation_rewards(d), -np.log(1 - d))


@settings(max_examples=100, deadline=None)
@given(teams(n_agents=st.integers(2, 5)), st.floats(0.0, 1.0), st.data())
def test_uniform_mix_keeps_the_sum_and_floors_every_share(case, mix, data):
    d, team_r = case
    active = data.draw(arrays(bool, d.shape))
    has_active = active.any(axis=1)
    shares = reward_shares(d, team_r, sign_aware=True, active=active, uniform_mix=mix)
    np.testing.assert_allclose(shares.sum(axis=1)[has_active], 1.0, rtol=1e-9)
    assert (shares[~active] == 0).all()
    floor = mix / np.maximum(active.sum(axis=1, keepdims=True), 1)
    assert (shares >= np.where(active, floor, 0.0) - 1e-12).all()
    rewards = decompose_rewards(d, team_r, sign_aware=True, bonus_coef=0.0, active=active, uniform_mix=mix)
    np.testing.assert_allclose(rewards.sum(axis=1)[has_active], team_r[has_active], atol=1e-9)


def test_uniform_mix_ends_are_the_paper_and_uniform_shares():
    d, team_r = np.array([[0.9, 0.5, 0.01]]), np.array([2.0])
    paper = reward_shares(d, team_r, sign_aware=True)
    np.testing.assert_array_equal(reward_shares(d, team_r, sign_aware=True, uniform_mix=0.0), paper)
    np.testing.assert_allclose(reward_shares(d, team_r, sign_aware=True, uniform_mix=1.0), 1 / 3)
    half = reward_shares(d, team_r, sign_aware=True, uniform_mix=0.5)
    np.testing.assert_allclose(half, 0.5 * paper + 0.5 / 3)
    assert list(np.argsort(half[0])) == list(np.argsort(paper[0]))  # the order of the agents is kept
    with pytest.raises(ValueError, match="uniform_mix"):
        mix_with_uniform(paper, 1.5)


def test_dropping_dead_shares_keeps_each_living_share_at_its_full_team_value():
    from edrd_sb3.core.decomposition import drop_dead_shares, normalize_weights

    active = np.array([[True, True, False], [True, True, True]])
    shares = normalize_weights(np.ones((2, 3)), active)  # uniform: 1/2 each once agent 2 of team 0 died
    dropped = drop_dead_shares(shares, active)
    np.testing.assert_allclose(dropped, np.full((2, 3), 1 / 3) * active)  # no windfall from a teammate's death
    np.testing.assert_allclose(drop_dead_shares(shares, None), shares)


def test_share_entropy_bounds():
    assert share_entropy(np.array([[1 / 3] * 3]))[0] == pytest.approx(np.log(3))
    assert share_entropy(np.array([[1.0, 0.0, 0.0]]))[0] == pytest.approx(0.0)
