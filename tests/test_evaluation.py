"""Team evaluation: one result per team episode on the env's own reward, and TeamEvalCallback's files."""

import numpy as np
import pytest
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from conftest import TeamTestEnv, make_demos
from edrd_sb3.envs.registry import make_parallel_env
from edrd_sb3.sb3.team_evaluation import TeamEvalCallback, evaluate_team_policy
from edrd_sb3.sb3.vec_env import make_vec_env
from edrd_sb3.sb3.reward_wrapper import EDRDRewardWrapper


class InfoMetricsEnv(TeamTestEnv):
    """TeamTestEnv whose final infos carry metrics, like the formation env (plus a non-numeric entry)."""

    def step(self, actions):
        obs, rewards, terms, truncs, infos = super().step(actions)
        if not self.agents:
            infos = {a: {"makespan": self.t, "success": True, "map": "m0"} for a in infos}
        return obs, rewards, terms, truncs, infos


def tiny_ppo(env, n_envs=2, **kwargs):
    venv, _ = make_vec_env(env, n_envs=n_envs, seed=0, **kwargs)
    return PPO("MlpPolicy", venv, n_steps=8, batch_size=16, n_epochs=1, seed=0, device="cpu"), venv


def hand_run_team_return(model, env, seed):
    """The team return of one deterministic episode, played by hand: sum over steps of the agents' mean reward."""
    observations, _ = env.reset(seed=seed)
    total, steps = 0.0, 0
    while env.agents:
        batch = np.stack([observations[a] for a in env.agents])
        actions, _ = model.predict(batch, deterministic=True)
        observations, rewards, _, _, _ = env.step({a: int(actions[i]) for i, a in enumerate(env.agents)})
        total += float(np.mean(list(rewards.values())))
        steps += 1
    return total, steps


def test_counts_team_episodes_and_scores_the_env_reward():
    model, venv = tiny_ppo("spread", env_kwargs={"max_cycles": 6})
    results = evaluate_team_policy(model, "spread", n_episodes=4, env_kwargs={"max_cycles": 6}, seed=3)
    assert results["team_return"].shape == (4,)  # 4 team episodes, not 4 * 3 agent slots
    assert results["ep_length"].tolist() == [6, 6, 6, 6]
    assert set(results) >= {"landmarks_covered", "collisions"}
    env = make_parallel_env("spread", {"max_cycles": 6})
    for k in range(4):
        expected, steps = hand_run_team_return(model, env, seed=3 + k)
        assert steps == 6
        assert results["team_return"][k] == pytest.approx(expected)
    venv.close()


def test_team_return_ignores_the_decomposed_reward():
    # TeamTestEnv reset with seed s pays s - 2 to every agent at each of its 5 steps.
    model, venv = tiny_ppo(TeamTestEnv)
    wrapped = EDRDRewardWrapper(venv, make_demos())
    model.set_env(wrapped)
    model.learn(48)
    results = evaluate_team_policy(model, TeamTestEnv(), n_episodes=3, seed=0)
    np.testing.assert_allclose(results["team_return"], [(s - 2.0) * 5 for s in range(3)])


def test_metrics_from_final_infos():
    model, _ = tiny_ppo(InfoMetricsEnv)
    results = evaluate_team_policy(model, InfoMetricsEnv, n_episodes=2)
    np.testing.assert_array_equal(results["makespan"], [5.0, 5.0])
    np.testing.assert_array_equal(results["success"], [1.0, 1.0])
    assert "map" not in results


def test_vecnormalize_statistics_are_used_frozen():
    model, venv = tiny_ppo(TeamTestEnv)
    vecnormalize = VecNormalize(venv)
    vecnormalize.reset()
    mean_before = vecnormalize.obs_rms.mean.copy()
    evaluate_team_policy(model, TeamTestEnv(), n_episodes=2, vecnormalize=vecnormalize)
    assert vecnormalize.training
    np.testing.assert_array_equal(vecnormalize.obs_rms.mean, mean_before)


def test_eval_callback_writes_evaluations_and_best_model(tmp_path, capsys):
    model, venv = tiny_ppo(InfoMetricsEnv)
    model.set_env(VecNormalize(venv))
    # one rollout = 8 steps * 6 slots = 48 timesteps; eval at 0 (before training), then every 24 -> 5 in 96
    callback = TeamEvalCallback(
        InfoMetricsEnv, n_eval_episodes=3, eval_freq=24, log_path=str(tmp_path), best_model_save_path=str(tmp_path)
    )
    model.learn(96, callback=callback)
    with np.load(tmp_path / "evaluations.npz") as data:
        assert data["timesteps"].tolist() == [0, 24, 48, 72, 96]
        assert data["results"].shape == (5, 3)
        assert data["ep_lengths"].shape == (5, 3)
        assert data["metric_makespan"].shape == (5, 3)
        np.testing.assert_allclose(data["results"], np.tile([-10.0, -5.0, 0.0], (5, 1)))
    assert (tmp_path / "best_model.zip").is_file()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".tmp-")]
    assert model.get_vec_normalize_env().training
    assert callback.best_mean_reward == pytest.approx(-5.0)
    out = capsys.readouterr().out
    assert "Eval num_timesteps=0," in out and "Eval num_timesteps=24" in out
    PPO.load(tmp_path / "best_model.zip")


def test_eval_callback_can_skip_the_evaluation_at_step_0(tmp_path):
    model, _ = tiny_ppo(TeamTestEnv)
    callback = TeamEvalCallback(TeamTestEnv, n_eval_episodes=1, eval_freq=24, eval_at_start=False, verbose=0)
    model.learn(48, callback=callback)
    assert callback.evaluations_timesteps == [24, 48]


def test_eval_callback_on_a_continued_model_waits_for_the_next_multiple():
    model, _ = tiny_ppo(TeamTestEnv)
    model.learn(48)
    callback = TeamEvalCallback(TeamTestEnv, n_eval_episodes=1, eval_freq=24, verbose=0)
    model.learn(48, callback=callback, reset_num_timesteps=False)
    assert callback.evaluations_timesteps == [72, 96]


def test_eval_callback_rejects_a_mismatched_env():
    model, _ = tiny_ppo(TeamTestEnv)
    with pytest.raises(ValueError, match="observation space"):
        model.learn(48, callback=TeamEvalCallback("spread", eval_freq=24))


def test_a_continued_run_keeps_the_carried_curve_even_without_evaluating_again(tmp_path):
    model, _ = tiny_ppo(TeamTestEnv)
    first = TeamEvalCallback(TeamTestEnv, n_eval_episodes=1, eval_freq=24, log_path=str(tmp_path / "a"), verbose=0)
    (tmp_path / "a").mkdir()
    model.learn(48, callback=first)
    second = TeamEvalCallback(TeamTestEnv, n_eval_episodes=1, eval_freq=10_000, log_path=str(tmp_path / "b"), verbose=0)
    (tmp_path / "b").mkdir()
    assert second.carry_history(str(tmp_path / "a" / "evaluations.npz"), model.num_timesteps) == 3
    model.learn(48, callback=second, reset_num_timesteps=False)  # no evaluation is due: the carried curve is written
    with np.load(tmp_path / "b" / "evaluations.npz") as data:
        assert data["timesteps"].tolist() == [0, 24, 48]


def test_each_map_plays_every_pool_map_once_whatever_the_seed():
    from edrd_sb3.envs.formation import FormationEnv

    played = []

    class RecordingFormation(FormationEnv):
        def reset(self, seed=None, options=None):
            out = super().reset(seed=seed, options=options)
            played.append(self.map_index)
            return out

    def factory():
        return RecordingFormation(map_size=32, obstacle_density=0.05, n_maps=3, max_steps=6)

    # the model's VecEnv gets plain copies: SuperSuit cloudpickles its factory, which rebinds a local class's methods
    model, venv = tiny_ppo(lambda: FormationEnv(map_size=32, obstacle_density=0.05, n_maps=3, max_steps=6))
    first = evaluate_team_policy(model, factory, n_episodes=6, seed=0, each_map=True)
    assert played[-6:] == [0, 1, 2, 0, 1, 2]
    other_seeds = evaluate_team_policy(model, factory, n_episodes=6, seed=500, each_map=True)
    # a deterministic policy from the map's fixed starts: the map alone decides the episode
    np.testing.assert_array_equal(first["team_return"], other_seeds["team_return"])
    evaluate_team_policy(model, factory, n_episodes=6, seed=0)
    assert played[-6:] != [0, 1, 2, 0, 1, 2]  # without it, maps are drawn at random
    with pytest.raises(ValueError, match="map pool"):
        evaluate_team_policy(model, TeamTestEnv(), n_episodes=1, each_map=True)
    auto = evaluate_team_policy(model, factory, n_episodes=6, seed=500, each_map="auto")
    assert played[-6:] == [0, 1, 2, 0, 1, 2]
    np.testing.assert_array_equal(auto["team_return"], first["team_return"])
    with pytest.raises(ValueError, match="'auto'"):
        evaluate_team_policy(model, factory, n_episodes=1, each_map="yes")
    venv.close()
