"""EDRDRewardWrapper and EDRDCallback inside real SB3 learning loops."""

import numpy as np
import pytest
import torch as th
from sb3_contrib import RecurrentPPO
from stable_baselines3 import A2C, PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import configure
from stable_baselines3.common.vec_env import VecNormalize

from edrd_sb3 import EDRDCallback, EDRDRewardWrapper, make_vec_env
from edrd_sb3.data.demonstrations import DemonstrationError
from edrd_sb3.core.decomposition import share_entropy

from conftest import make_demos


def edrd_env(factory, n_envs=4, **kwargs):
    venv, _ = make_vec_env(factory, n_envs=n_envs, seed=0)
    return EDRDRewardWrapper(venv, make_demos(), **kwargs)


def step_all(venv, action=0):
    return venv.step(np.full(venv.num_envs, action, dtype=np.int64))


@pytest.mark.parametrize("sign_aware", [True, False])
def test_each_team_rewards_sum_to_its_own_team_reward(team_env_factory, sign_aware):
    venv = edrd_env(team_env_factory, sign_aware=sign_aware)
    venv.reset()
    for _ in range(7):  # crosses an episode boundary
        _, rewards, _, infos = venv.step(np.random.default_rng(0).integers(0, 3, venv.num_envs))
        per_team = rewards.reshape(4, 3).sum(axis=1)
        np.testing.assert_allclose(per_team, [-2.0, -1.0, 0.0, 1.0], atol=1e-5)
        assert [infos[3 * k]["team_reward"] for k in range(4)] == [-2.0, -1.0, 0.0, 1.0]
        shares = np.array([info["reward_share"] for info in infos]).reshape(4, 3)
        np.testing.assert_allclose(shares.sum(axis=1), 1.0, atol=1e-9)


def test_uniform_mix_moves_the_shares_towards_uniform_and_keeps_the_team_sum(team_env_factory):
    actions = np.random.default_rng(0).integers(0, 3, 12)
    shares = {}
    for mix in (0.0, 0.5):
        venv = edrd_env(team_env_factory, uniform_mix=mix, seed=0)
        venv.reset()
        _, rewards, _, infos = venv.step(actions)
        np.testing.assert_allclose(rewards.reshape(4, 3).sum(axis=1), [-2.0, -1.0, 0.0, 1.0], atol=1e-5)
        shares[mix] = np.array([info["reward_share"] for info in infos])
    np.testing.assert_allclose(shares[0.5], 0.5 * shares[0.0] + 0.5 / 3, atol=1e-9)
    venv, _ = make_vec_env(team_env_factory, n_envs=1)
    with pytest.raises(ValueError, match="uniform_mix"):
        EDRDRewardWrapper(venv, make_demos(), uniform_mix=-0.1)


def test_team_mode_leaves_rewards_untouched(team_env_factory):
    venv = edrd_env(team_env_factory, mode="team")
    venv.reset()
    _, rewards, _, _ = step_all(venv)
    np.testing.assert_allclose(rewards, np.repeat([-2.0, -1.0, 0.0, 1.0], 3))
    assert venv.reward_model is None  # no discriminator is built, trained or fed


def test_uniform_mode_splits_r_evenly_without_a_discriminator(team_env_factory):
    venv, _ = make_vec_env(team_env_factory, n_envs=4, seed=0)
    venv = EDRDRewardWrapper(venv, mode="uniform")  # needs no demonstrations
    venv.reset()
    _, rewards, _, infos = step_all(venv)
    np.testing.assert_allclose(rewards, np.repeat([-2.0, -1.0, 0.0, 1.0], 3) / 3, atol=1e-6)
    assert {info["reward_share"] for info in infos} == {1 / 3}


def test_edrd_mode_without_demonstrations_says_what_to_pass(team_env_factory):
    venv, _ = make_vec_env(team_env_factory, n_envs=2)
    with pytest.raises(ValueError, match="pass demonstrations"):
        EDRDRewardWrapper(venv)


def test_gail_mode_ignores_the_team_reward(team_env_factory):
    class ShiftedTeamEnv(team_env_factory):
        """The same observations, a team reward 5 higher."""

        def step(self, actions):
            obs, rewards, terms, truncs, infos = super().step(actions)
            return obs, {a: r + 5.0 for a, r in rewards.items()}, terms, truncs, infos

    plain = edrd_env(team_env_factory, mode="gail")
    shifted = EDRDRewardWrapper(
        make_vec_env(ShiftedTeamEnv, n_envs=4, seed=0)[0], mode="gail", reward_model=plain.reward_model
    )
    plain.reset(), shifted.reset()
    actions = np.random.default_rng(0).integers(0, 3, (7, plain.num_envs))
    for step_actions in actions:  # crosses an episode boundary
        _, rewards, _, infos = plain.step(step_actions)
        _, shifted_rewards, _, shifted_infos = shifted.step(step_actions)
        assert [i["team_reward"] + 5.0 for i in infos] == [i["team_reward"] for i in shifted_infos]  # R differs
        np.testing.assert_array_equal(rewards, shifted_rewards)  # the rewards do not
        assert (rewards > 0).all()  # -log(1 - D) > 0 whatever R


def test_pairs_are_the_observation_before_the_action(team_env_factory):
    venv = edrd_env(team_env_factory)
    obs0 = venv.reset()
    step_all(venv, action=2)
    np.testing.assert_array_equal(venv.reward_model.pairs.obs[:12], obs0)
    np.testing.assert_array_equal(venv.reward_model.pairs.actions[:12], 2)


@pytest.mark.parametrize("loss", ["least_squares", "bce"])
def test_discriminator_separates_a_separable_case(team_env_factory, loss):
    # expert always plays 0; the agents (uniform random) rarely do
    venv = edrd_env(team_env_factory, loss=loss)
    callback = EDRDCallback(n_updates=40, batch_size=64, learning_rate=3e-3)
    model = PPO("MlpPolicy", venv, n_steps=16, batch_size=192, n_epochs=1, learning_rate=0.0, seed=0)
    model.learn(16 * 12 * 4, callback=callback)
    m = callback.last_metrics
    assert m["d_expert"] > 0.7 and m["d_agent"] < 0.5, m
    # and the share follows D: an agent that acts like the expert gets more of a positive R
    obs = venv.reset()
    actions = np.tile([0, 1, 2], 4)
    d = venv.reward_model.score(obs, actions).reshape(4, 3)
    assert (d[:, 0] > d[:, 1]).all() and (d[:, 0] > d[:, 2]).all()


def test_gradient_penalty_keeps_the_discriminator_from_saturating(team_env_factory):
    def d_agent_after_training(grad_penalty):
        venv = edrd_env(team_env_factory, grad_penalty=grad_penalty, learning_rate=3e-3)
        callback = EDRDCallback(n_updates=60, batch_size=64)
        PPO("MlpPolicy", venv, n_steps=16, batch_size=192, n_epochs=1, learning_rate=0.0, seed=0).learn(
            16 * 12 * 4, callback=callback
        )
        return callback.last_metrics

    plain, penalised = d_agent_after_training(0.0), d_agent_after_training(10.0)
    assert penalised["grad_penalty"] > 0 and plain["grad_penalty"] == 0
    assert penalised["d_expert"] > penalised["d_agent"]  # still separates ...
    assert penalised["d_agent"] > 2 * plain["d_agent"]  # ... without pushing D to 0 on the agents


@pytest.mark.parametrize("loss", ["least_squares", "bce"])
def test_label_smoothing_keeps_the_discriminator_off_zero_and_one(team_env_factory, loss):
    def metrics_after_training(label_smoothing):
        venv = edrd_env(team_env_factory, loss=loss, grad_penalty=0.0, label_smoothing=label_smoothing, learning_rate=3e-3)
        callback = EDRDCallback(n_updates=60, batch_size=64)
        PPO("MlpPolicy", venv, n_steps=16, batch_size=192, n_epochs=1, learning_rate=0.0, seed=0).learn(
            16 * 12 * 4, callback=callback
        )
        return callback.last_metrics

    plain, smoothed = metrics_after_training(0.0), metrics_after_training(0.25)
    assert plain["d_agent"] < 0.1, plain  # the separable case saturates without smoothing ...
    assert smoothed["d_expert"] > smoothed["d_agent"] + 0.2, smoothed  # ... smoothing still separates ...
    assert smoothed["d_agent"] > 0.15 and smoothed["d_expert"] < 0.85, smoothed  # ... near its targets


@pytest.mark.parametrize("min_feature_std", [1e-2, 1.0])
def test_an_input_the_expert_never_varies_is_at_most_one_over_min_feature_std_out(team_env_factory, min_feature_std):
    # the demos' expert always plays action 0, so the one-hot bit of action 1 has std 0 among its pairs
    venv = edrd_env(team_env_factory, min_feature_std=min_feature_std)
    discriminators = venv.reward_model.discriminators
    obs = np.zeros((1, 3), dtype=np.float32)
    expert_like, other = (discriminators.features(obs, np.array([a]), 0).numpy()[0] for a in (0, 1))
    action_1_bit = 3 + 1
    assert other[action_1_bit] == pytest.approx(1.0 / min_feature_std)
    assert expert_like[action_1_bit] == pytest.approx(0.0)
    with pytest.raises(ValueError, match="min_feature_std must be > 0"):
        edrd_env(team_env_factory, min_feature_std=0.0)


@pytest.mark.parametrize("algo", [PPO, A2C, RecurrentPPO])
def test_learn_runs_with_every_algorithm_and_logs(team_env_factory, algo, tmp_path):
    venv = edrd_env(team_env_factory)
    policy = "MlpLstmPolicy" if algo is RecurrentPPO else "MlpPolicy"
    kwargs = dict(n_steps=8, batch_size=96, n_epochs=2) if algo is not A2C else dict(n_steps=5)
    model = algo(policy, venv, seed=0, **kwargs)
    model.set_logger(configure(str(tmp_path), ["csv"]))
    callback = EDRDCallback(n_updates=2, batch_size=32)
    model.learn(200, callback=callback, log_interval=1)
    assert callback.n_rollouts >= 2
    for key in ("loss", "expert_accuracy", "agent_accuracy", "d_expert", "d_agent", "share_entropy"):
        assert key in callback.last_metrics
    header = open(tmp_path / "progress.csv").readline()
    assert "edrd/loss" in header and "edrd/share_entropy" in header and "edrd/share/0" in header


def test_share_statistics_say_who_is_paid_and_the_least_paid_living_agent(team_env_factory):
    reward_model = edrd_env(team_env_factory).reward_model
    reward_model.pop_share_statistics()  # whatever the env's first steps recorded
    reward_model.record_shares(np.array([[0.5, 0.3, 0.2], [0.2, 0.2, 0.6]]), np.array([[0.9, 0.5, 0.1], [0.2, 0.2, 0.2]]))
    # agent 2 out of the episode: not the least paid, and its D is not the policy's
    reward_model.record_shares(np.array([[0.5, 0.5, 0.0]]), np.array([[0.4, 0.6, 0.99]]))
    stats = reward_model.pop_share_statistics()
    assert stats["d_policy"] == pytest.approx((0.9 + 0.5 + 0.1 + 0.2 + 0.2 + 0.2 + 0.4 + 0.6) / 8)
    assert [stats[f"share/{i}"] for i in range(3)] == pytest.approx([0.4, 1.0 / 3, 0.8 / 3])
    assert stats["share_min"] == pytest.approx((0.2 + 0.2 + 0.5) / 3)
    assert stats["share_entropy"] == pytest.approx(
        (share_entropy(np.array([[0.5, 0.3, 0.2]]))[0] + share_entropy(np.array([[0.2, 0.2, 0.6]]))[0] + np.log(2)) / 3
    )
    assert reward_model.pop_share_statistics() == {}  # reset: the next rollout starts afresh


def test_train_until_freezes_the_discriminator_and_keeps_logging_the_shares(team_env_factory):
    class PairsAtRolloutEnd(BaseCallback):
        def __init__(self):
            super().__init__()
            self.counts = []

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:  # runs before EDRDCallback's, which trains on or drops the pairs
            self.counts.append(len(self.training_env.reward_model.pairs))

    def discriminator_after(train_until, rollouts):
        venv = edrd_env(team_env_factory)
        model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, seed=0)  # 12 slots: 96 timesteps per rollout
        callback, probe = EDRDCallback(n_updates=2, batch_size=16, train_until=train_until), PairsAtRolloutEnd()
        states = [{k: v.clone() for k, v in venv.reward_model.discriminators.networks.state_dict().items()}]
        for _ in range(rollouts):
            model.learn(96, callback=[probe, callback], reset_num_timesteps=False)
            states.append({k: v.clone() for k, v in venv.reward_model.discriminators.networks.state_dict().items()})
        return states, callback, probe.counts

    frozen, callback, pair_counts = discriminator_after(train_until=192, rollouts=4)
    assert callback.frozen and "share_entropy" in callback.last_metrics and "loss" not in callback.last_metrics
    assert 0 < callback.last_metrics["d_policy"] < 1  # what the frozen D makes of the policy's pairs
    assert not all(th.equal(frozen[0][k], frozen[1][k]) for k in frozen[0])  # trained after the first rollout (96)
    assert all(th.equal(frozen[1][k], frozen[4][k]) for k in frozen[1])  # and never from 192 timesteps on
    assert pair_counts == [96, 96, 0, 0]  # once frozen, the rollouts' pairs are not even recorded
    assert len(callback.reward_model.pairs) == 0
    trained, _, pair_counts = discriminator_after(train_until=None, rollouts=4)
    assert not all(th.equal(trained[1][k], trained[4][k]) for k in trained[1])
    assert pair_counts == [96] * 4
    with pytest.raises(ValueError, match="train_until must be a whole number of timesteps"):
        EDRDCallback(train_until=-1)


def test_max_accuracy_trains_d_only_while_it_cannot_yet_tell_the_team_from_the_expert(team_env_factory):
    # expert always plays 0, the untrained policy plays uniformly: D learns to be right about 2/3 of agent pairs
    def d_weights_by_rollout(max_accuracy):
        venv = edrd_env(team_env_factory, learning_rate=3e-3)
        callback = EDRDCallback(n_updates=20, batch_size=64, max_accuracy=max_accuracy)
        model = PPO("MlpPolicy", venv, n_steps=16, batch_size=192, n_epochs=1, learning_rate=0.0, seed=0)
        states, metrics = [], []
        for _ in range(4):
            model.learn(16 * 12, callback=callback, reset_num_timesteps=False)
            states.append({k: v.clone() for k, v in venv.reward_model.discriminators.networks.state_dict().items()})
            metrics.append(callback.last_metrics)
        return states, metrics, callback, venv

    states, metrics, callback, venv = d_weights_by_rollout(max_accuracy=0.6)
    assert metrics[0]["trained"] == 1.0 and metrics[0]["gate_accuracy"] < 0.6  # an untrained D is near chance
    assert "loss" in metrics[0]
    later = [m for m in metrics[1:] if m["trained"] == 0.0]
    assert later and all("loss" not in m for m in later)  # accurate enough: skipped
    i = next(i for i in range(1, 4) if metrics[i]["trained"] == 0.0)
    assert all(th.equal(states[i - 1][k], states[i][k]) for k in states[i])  # a skipped round leaves D as it was
    assert "share_entropy" in metrics[i]  # the shares are still logged
    # a D that no longer tells them apart (here: D = 0.5 everywhere, output layer zeroed) trains again
    output_layer = [layer for layer in venv.reward_model.discriminators.networks.modules() if isinstance(layer, th.nn.Linear)][-1]
    with th.no_grad():
        output_layer.weight.zero_(), output_layer.bias.zero_()
    venv.reward_model.discriminators.refresh()
    callback.model.learn(16 * 12, callback=callback, reset_num_timesteps=False)
    assert callback.last_metrics["gate_accuracy"] == 0.0 and callback.last_metrics["trained"] == 1.0
    assert "loss" in callback.last_metrics
    _, ungated, _, _ = d_weights_by_rollout(max_accuracy=None)
    assert all("loss" in m and "gate_accuracy" not in m for m in ungated)
    with pytest.raises(ValueError, match="max_accuracy must be in"):
        EDRDCallback(max_accuracy=0.5)


def test_a_learning_rate_schedule_sets_d_s_rate_before_every_round(team_env_factory):
    class RatesAfterEachRound(BaseCallback):
        def __init__(self, edrd_callback):
            super().__init__()
            self.edrd_callback, self.rates = edrd_callback, []

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:  # runs after EDRDCallback's round
            rate = self.edrd_callback.last_metrics["learning_rate"]
            assert self.training_env.reward_model.discriminators.optimizer.param_groups[0]["lr"] == rate
            self.rates.append(rate)

    venv = edrd_env(team_env_factory)
    callback = EDRDCallback(n_updates=1, batch_size=16, learning_rate=lambda progress: 1e-3 * progress)
    probe = RatesAfterEachRound(callback)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, seed=0)  # 96 timesteps per rollout
    model.learn(96 * 3, callback=[callback, probe])
    # the progress the policy update right after the round reads: 1/3 of the run left after the first of 3 rollouts
    assert probe.rates == pytest.approx([2e-3 / 3, 1e-3 / 3, 0.0])
    model.learn(96 * 3, callback=[callback, probe], reset_num_timesteps=False)  # continued, as a resumed run is
    assert probe.rates[3:] == pytest.approx([1e-3 / 3, 1e-3 / 6, 0.0])  # 4, 5, 6 of 6 rollouts


def test_works_below_vecnormalize(team_env_factory):
    venv = VecNormalize(edrd_env(team_env_factory))
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, seed=0)
    callback = EDRDCallback(n_updates=1, batch_size=16)
    model.learn(100, callback=callback)
    assert callback.reward_model is venv.venv.reward_model


def test_callback_without_wrapper_says_what_to_do(team_env_factory):
    venv, _ = make_vec_env(team_env_factory, n_envs=2)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=16)
    with pytest.raises(ValueError, match="EDRDRewardWrapper"):
        model.learn(16, callback=EDRDCallback())


def test_discriminator_state_round_trips(team_env_factory, tmp_path):
    venv = edrd_env(team_env_factory)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, seed=0)
    path = str(tmp_path / "disc.pt")
    model.learn(100, callback=EDRDCallback(n_updates=3, save_path=path))
    fresh = edrd_env(team_env_factory, seed=1)
    trained = venv.reward_model.discriminators.networks.parameters()
    assert not all(th.equal(a, b) for a, b in zip(trained, fresh.reward_model.discriminators.networks.parameters()))
    fresh.reward_model.load(path)
    for a, b in zip(venv.reward_model.discriminators.networks.parameters(), fresh.reward_model.discriminators.networks.parameters()):
        assert th.equal(a, b)
    # the minibatch sampling continues where the saved model stopped
    assert fresh.reward_model.rng.bit_generator.state == venv.reward_model.rng.bit_generator.state


def test_heterogeneous_agents_get_one_discriminator_per_type(tmp_path):
    from edrd_sb3 import collect_demonstrations

    demos = collect_demonstrations("communication", 60, progress=False)
    venv, layout = make_vec_env("communication", n_envs=2, seed=0)
    venv = EDRDRewardWrapper(venv, demos)
    assert len(venv.reward_model.discriminators.networks) == 2 and layout.type_names == ["speaker", "listener"]
    callback = EDRDCallback(n_updates=2, batch_size=16)
    PPO("MlpPolicy", venv, n_steps=8, batch_size=16, seed=0).learn(32, callback=callback)
    assert "loss/speaker" in callback.last_metrics and "loss/listener" in callback.last_metrics
    # with the gate, a type D skips keeps its own columns: one gated type does not rename the other's
    venv.reward_model._accuracy = lambda type_id, rows, batch_size: [0.99, 0.6][type_id]  # speaker, listener
    callback = EDRDCallback(n_updates=2, batch_size=16, max_accuracy=0.9)
    PPO("MlpPolicy", venv, n_steps=8, batch_size=16, seed=0).learn(32, callback=callback)
    m = callback.last_metrics
    assert "loss/speaker" not in m and m["loss"] == m["loss/listener"]
    assert (m["trained/speaker"], m["trained/listener"], m["trained"]) == (0.0, 1.0, 0.5)
    assert (m["gate_accuracy/speaker"], m["gate_accuracy/listener"]) == (0.99, 0.6)


def test_mismatched_demos_are_rejected(team_env_factory):
    venv, _ = make_vec_env(team_env_factory, n_envs=2)
    with pytest.raises(DemonstrationError, match="2 agents per step, the env has 3"):
        EDRDRewardWrapper(venv, make_demos(n_agents=2))
    with pytest.raises(ValueError, match="Unknown reward mode"):
        EDRDRewardWrapper(venv, make_demos(), mode="shapley")


def test_nan_observations_raise_a_clear_error(team_env_factory):
    venv = edrd_env(team_env_factory)
    venv.reset()
    venv._last_obs[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN/inf observations"):
        step_all(venv)


def test_fast_scoring_matches_the_torch_networks_after_training(tmp_path):
    from edrd_sb3 import collect_demonstrations

    venv, _ = make_vec_env("communication", n_envs=3, seed=0)
    venv = EDRDRewardWrapper(venv, collect_demonstrations("communication", 60, progress=False))
    PPO("MlpPolicy", venv, n_steps=8, batch_size=48, seed=0).learn(96, callback=EDRDCallback(n_updates=3, batch_size=16))
    obs = venv.reset()
    actions = np.arange(venv.num_envs) % 5
    disc = venv.reward_model.discriminators
    expected = np.empty(venv.num_envs)
    with th.no_grad():
        for type_id in (0, 1):
            rows = venv.layout.slot_type_ids == type_id
            expected[rows] = th.sigmoid(disc.logits(obs[rows], actions[rows], type_id)).numpy()
    np.testing.assert_allclose(venv.reward_model.score(obs, actions), expected, rtol=1e-5, atol=1e-6)


def test_diverged_discriminator_raises(team_env_factory):
    venv = edrd_env(team_env_factory)
    venv.reset()
    with th.no_grad():
        next(venv.reward_model.discriminators.networks.parameters()).fill_(float("nan"))
    venv.reward_model.discriminators.refresh()
    with pytest.raises(FloatingPointError, match="discriminator produced NaN"):
        step_all(venv)


def test_user_built_supersuit_env_with_n_agents(team_env_factory):
    import supersuit as ss

    vec = ss.concat_vec_envs_v1(ss.pettingzoo_env_to_vec_env_v1(team_env_factory()), 2, base_class="stable_baselines3")
    venv = EDRDRewardWrapper(vec, make_demos(), n_agents=3)
    venv.reset()
    _, rewards, _, _ = step_all(venv)
    np.testing.assert_allclose(rewards.reshape(2, 3).sum(axis=1), [-2.0, -2.0], atol=1e-5)
    with pytest.raises(ValueError, match="not a multiple of n_agents=4"):
        EDRDRewardWrapper(vec, make_demos(n_agents=4), n_agents=4)


def test_agents_flagged_inactive_get_nothing_and_the_team_still_sums_to_r(team_env_factory):
    venv = edrd_env(team_env_factory)
    venv.reset()
    base_step_wait = venv.venv.step_wait

    def step_wait_with_a_dead_agent():
        obs, rewards, dones, infos = base_step_wait()
        infos[1]["active"] = False  # agent 1 of team 0
        return obs, rewards, dones, infos

    venv.venv.step_wait = step_wait_with_a_dead_agent
    _, rewards, _, infos = step_all(venv)
    assert rewards[1] == 0.0 and infos[1]["reward_share"] == 0.0
    np.testing.assert_allclose(rewards.reshape(4, 3).sum(axis=1), [-2.0, -1.0, 0.0, 1.0], atol=1e-5)


def test_same_seed_gives_the_same_discriminator_and_another_seed_does_not(team_env_factory):
    def trained(seed):
        venv = edrd_env(team_env_factory, seed=seed)
        PPO("MlpPolicy", venv, n_steps=8, batch_size=32, seed=seed).learn(96, callback=EDRDCallback(n_updates=3, batch_size=16))
        return [p.detach().clone() for p in venv.reward_model.discriminators.networks.parameters()]

    first, again, other = trained(3), trained(3), trained(4)
    assert all(th.equal(a, b) for a, b in zip(first, again))
    assert not all(th.equal(a, b) for a, b in zip(first, other))
