"""The formation grid world: API, collisions, rewards, metrics, maps, seeding, SuperSuit, the expert."""

import io
import math
import pickle

import numpy as np
import pytest
import yaml
from pettingzoo.test import parallel_api_test

from edrd_sb3.envs import formation, get_env_spec
from edrd_sb3.envs.formation import (
    PAPER_DEMO_COUNTS,
    PAPER_MAP_SIZES,
    FormationEnv,
    corner_cells,
    default_formation,
)
from edrd_sb3.data.recorder import run_episode
from edrd_sb3.envs.grid import bfs_distances
from edrd_sb3.experts.formation_planner import FormationExpert

STAY, UP, DOWN, LEFT, RIGHT = range(5)
AGENTS = ["agent_0", "agent_1", "agent_2"]


def tiny_env(starts, goals=None, obstacles=(), size=5, **kwargs) -> FormationEnv:
    """A ``size`` x ``size`` map with the given obstacle cells and agent cells."""
    grid = np.zeros((size, size), dtype=bool)
    for cell in obstacles:
        grid[cell] = True
    goals = goals if goals is not None else corner_cells(default_formation(3), size, size)[1]
    env = FormationEnv(maps=[grid], starts=starts, goals=goals, **kwargs)
    env.reset(seed=0)
    return env


def step(env: FormationEnv, *actions: int):
    return env.step(dict(zip(AGENTS, actions)))


def test_parallel_api():
    parallel_api_test(get_env_spec("formation-32-0.05").make(), num_cycles=300)


def test_registry_names_and_demo_counts():
    for size in (32, 64, 128, 256, 512):
        for density in (0.05, 0.15):
            spec = get_env_spec(f"formation-{size}-{density}")
            assert spec.default_kwargs["map_size"] == size and spec.expert is not None
            assert str(PAPER_DEMO_COUNTS[size]) in spec.description
    assert PAPER_DEMO_COUNTS == {size: 2 * size for size in PAPER_MAP_SIZES}  # paper Table 1: 64 ... 1024
    with pytest.raises(TypeError, match="not_a_kwarg"):
        get_env_spec("formation-32-0.05").make(not_a_kwarg=1)


def test_spaces_and_observation_layout():
    env = FormationEnv(map_size=32, obstacle_density=0.05)
    obs, infos = env.reset(seed=3)
    assert set(obs) == set(AGENTS) and infos == {a: {} for a in AGENTS}
    v = env.view_size
    assert env.observation_space("agent_0").shape == (2 * v * v + 5 + 3,)
    for i, a in enumerate(AGENTS):
        o = obs[a]
        assert env.observation_space(a).contains(o)
        window = o[: v * v].reshape(v, v)
        if a != "agent_2":
            assert window[:4].all()  # on the top row: everything above is outside the map
        if a == "agent_0":
            assert window[:, 5:].all()  # in the corner: everything to the right is outside too
        agents = o[v * v : 2 * v * v].reshape(v, v)
        assert agents.sum() == 2 and agents[4, 4] == 0
        np.testing.assert_allclose(o[2 * v * v + 3 : 2 * v * v + 5], 0.0, atol=1e-6)  # in formation at start
        assert o[-3 + i] == 1.0 and o[-3:].sum() == 1.0
    # agent_0 at (0, 31) sees agent_1 at (0, 30) left of it and agent_2 at (1, 31) below it
    agents0 = obs["agent_0"][v * v : 2 * v * v].reshape(v, v)
    assert agents0[4, 3] == 1 and agents0[5, 4] == 1
    direction = obs["agent_0"][2 * v * v : 2 * v * v + 2]
    assert direction[0] > 0 and direction[1] < 0 and math.isclose(float(np.hypot(*direction)), 1.0, rel_tol=1e-5)


@pytest.mark.parametrize(
    "starts, obstacles, actions, kind",
    [
        ([(0, 4), (0, 3), (1, 4)], (), (UP, STAY, STAY), "border"),
        ([(0, 4), (0, 3), (1, 4)], (), (RIGHT, STAY, STAY), "border"),
        ([(0, 4), (0, 3), (1, 4)], [(0, 2)], (STAY, LEFT, STAY), "obstacle"),
        ([(0, 4), (0, 2), (1, 4)], (), (LEFT, RIGHT, STAY), "vertex"),
        ([(0, 4), (0, 3), (2, 3)], (), (STAY, DOWN, UP), "vertex"),
        ([(0, 4), (0, 3), (1, 4)], (), (LEFT, RIGHT, STAY), "swap"),
        ([(0, 4), (0, 3), (1, 4)], (), (DOWN, STAY, UP), "swap"),
    ],
)
def test_collisions_end_the_episode_for_everyone(starts, obstacles, actions, kind):
    env = tiny_env(starts, obstacles=obstacles)
    obs, rew, term, trunc, info = step(env, *actions)
    assert env.last_collision == kind
    assert all(term.values()) and not any(trunc.values()) and env.agents == []
    assert set(rew.values()) == {-10.0}
    assert env.positions.tolist() == [list(s) for s in starts]  # on a collision nobody moves
    for a in AGENTS:
        assert info[a]["collision"] == 1.0 and info[a]["success"] == 0.0 and info[a]["makespan"] == 1.0
    with pytest.raises(RuntimeError, match="reset"):
        step(env, STAY, STAY, STAY)


def test_following_is_not_a_collision():
    env = tiny_env([(0, 4), (0, 3), (1, 4)])
    _, _, term, _, _ = step(env, DOWN, STAY, DOWN)  # agent_0 enters the cell agent_2 leaves
    assert env.last_collision is None and not any(term.values())


def test_hand_computed_episode_metrics():
    # Goals (3, 1), (3, 0), (4, 1); formation centred offsets (-1/3, 1/3), (-1/3, -2/3), (2/3, 1/3).
    env = tiny_env([(2, 1), (2, 0), (3, 2)], reward_preset="R1", formation_coef=0.5)
    loss1, loss2 = 4 * math.sqrt(2) / 9, 4 / 9  # worked out by hand from the slot definition
    _, rew, term, _, info = step(env, DOWN, DOWN, STAY)  # distances (1, 1, 2) -> (0, 0, 2)
    assert not any(term.values()) and info == {a: {} for a in AGENTS}
    assert rew["agent_0"] == pytest.approx(2 / 3 - 0.5 * loss1)
    _, rew, _, _, _ = step(env, STAY, STAY, DOWN)  # agent_2: 2 -> 1
    assert rew["agent_1"] == pytest.approx(1 / 3 - 0.5 * loss2)
    _, rew, term, trunc, info = step(env, STAY, STAY, LEFT)  # agent_2 reaches its goal: team done
    assert rew["agent_2"] == pytest.approx(1 / 3 + 10.0)
    assert all(term.values()) and not any(trunc.values())
    expected_return = 2 / 3 - 0.5 * loss1 + 1 / 3 - 0.5 * loss2 + 1 / 3 + 10.0
    for a in AGENTS:
        assert info[a]["makespan"] == 3.0
        assert info[a]["formation_loss"] == pytest.approx((loss1 + loss2 + 0.0) / 3)
        assert info[a]["success"] == 1.0 and info[a]["collision"] == 0.0
        assert info[a]["mean_step_reward"] == pytest.approx(expected_return / 3)


@pytest.mark.parametrize(
    "preset, expected",
    [("R0", 1.0 + 10.0), ("R1", 1.0 + 10.0), ("R2", 10.0), ("R3", 10.0)],  # in formation: no loss
)
def test_reward_presets_at_the_goal(preset, expected):
    env = tiny_env([(2, 1), (2, 0), (3, 1)], reward_preset=preset)
    _, rew, term, _, info = step(env, DOWN, DOWN, DOWN)
    assert all(term.values()) and info["agent_0"]["success"] == 1.0
    assert all(r == pytest.approx(expected) for r in rew.values())


def test_sparse_rewards_are_zero_on_the_way():
    env = tiny_env([(0, 4), (0, 3), (1, 4)], reward_preset="R2")
    _, rew, _, _, _ = step(env, DOWN, DOWN, DOWN)
    assert set(rew.values()) == {0.0}
    env = tiny_env([(0, 4), (0, 3), (1, 4)], reward_preset="R3", formation_coef=2.0)
    _, rew, _, _, _ = step(env, DOWN, STAY, STAY)  # out of formation -> penalised
    assert rew["agent_0"] < 0


def test_truncation_at_max_steps():
    env = tiny_env([(0, 4), (0, 3), (1, 4)], max_steps=3)
    for t in range(3):
        _, _, term, trunc, info = step(env, STAY, STAY, STAY)
    assert all(trunc.values()) and not any(term.values())
    assert info["agent_0"]["makespan"] == 3.0 and info["agent_0"]["success"] == 0.0
    assert FormationEnv(map_size=64).max_steps == 256


@pytest.mark.parametrize("size, density, n_maps", [(32, 0.05, 100), (32, 0.15, 100), (128, 0.15, 10)])
def test_every_generated_map_is_solvable(size, density, n_maps):
    env = FormationEnv(map_size=size, obstacle_density=density, n_maps=n_maps)
    starts, goals = env.starts.tolist(), env.goals.tolist()
    fractions = []
    for k in range(n_maps):
        grid = env.pool_map(k)
        for s, g in zip(starts, goals):
            assert not grid[tuple(s)] and not grid[tuple(g)]
            assert bfs_distances(~grid, tuple(g))[tuple(s)] >= 0
        fractions.append(grid.mean())
    assert abs(np.mean(fractions) - density) < 0.02


def test_seeding_and_pools():
    a, b = FormationEnv(map_size=32, seed=5), FormationEnv(map_size=32, seed=5)
    assert all((a.pool_map(k) == b.pool_map(k)).all() for k in range(5))
    other = FormationEnv(map_size=32, seed=6)
    held_out = FormationEnv(map_size=32, seed=5, map_pool="eval")
    assert not (a.pool_map(0) == other.pool_map(0)).all()
    assert not any((a.pool_map(k) == held_out.pool_map(j)).all() for k in range(10) for j in range(10))

    def rollout(env, seed):
        env.reset(seed=seed)
        rng, trace = np.random.default_rng(seed), [env.map_index]
        for _ in range(3):
            env.reset()
            trace.append(env.map_index)
            while env.agents:
                obs, rew, *_ = env.step({ag: int(rng.integers(5)) for ag in env.agents})
                trace.append(round(rew["agent_0"], 6))
        return trace

    assert rollout(a, 11) == rollout(b, 11)
    assert rollout(a, 11) != rollout(a, 12)


def test_map_index_option_and_pickle():
    env = FormationEnv(map_size=32)
    env.reset(seed=0, options={"map_index": 7})
    assert env.map_index == 7 and (env.obstacles == env.pool_map(7)).all()
    step(env, DOWN, DOWN, DOWN)
    clone = pickle.loads(pickle.dumps(env))
    for e in (env, clone):
        e.reset(seed=4)
    assert env.map_index == clone.map_index
    out_env, out_clone = step(env, LEFT, LEFT, LEFT), step(clone, LEFT, LEFT, LEFT)
    np.testing.assert_array_equal(out_env[0]["agent_1"], out_clone[0]["agent_1"])


def test_env_copies_share_each_pool_map_once(monkeypatch):
    """A vec env's copies (and pickled clones) build a pool map once per process, read-only, keyed by
    everything the map depends on; the cache stays inside its byte budget."""
    monkeypatch.setattr(formation, "_MAP_CACHE", type(formation._MAP_CACHE)())
    env = FormationEnv(map_size=32)
    clone = pickle.loads(pickle.dumps(env))
    assert clone.pool_map(5) is env.pool_map(5)
    env.reset(seed=0)
    assert not env.goal_distances.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        env.obstacles[0, 0] = True
    others = [FormationEnv(map_size=32, map_pool="eval"), FormationEnv(map_size=32, seed=1), FormationEnv(map_size=32, view_size=5)]
    for other in others:
        assert other.pool_map(5) is not env.pool_map(5)
    assert not (others[0].pool_map(5) == env.pool_map(5)).all()
    custom = [env.pool_map(1).copy()]
    user = FormationEnv(maps=custom)
    assert FormationEnv(maps=[custom[0].copy()]).pool_map(0) is user.pool_map(0)  # custom maps: keyed by content
    assert custom[0].flags.writeable  # the caller's array is left alone
    entry_bytes = sum(a.nbytes for a in env._map_entry(0))
    monkeypatch.setattr(formation, "_CACHE_BYTES", 3 * entry_bytes)
    for k in range(10):
        env.pool_map(k)
    assert len(formation._MAP_CACHE) == 3 and env._map_entry(9) is env._map_entry(9)  # the most recent maps stay
    assert formation._MAP_CACHE.nbytes == sum(a.nbytes for e in formation._MAP_CACHE.values() for a in e)


def test_a_pool_map_does_not_depend_on_the_pool_size():
    """benchmarks/grids/formation_fresh_maps.yml trains on 100000 maps and still evaluates on the 100 held-out ones."""
    small, large = FormationEnv(map_size=32, map_pool="eval"), FormationEnv(map_size=32, map_pool="eval", n_maps=100000)
    for k in (0, 57, 99):
        np.testing.assert_array_equal(small.pool_map(k), large.pool_map(k))
    assert not (FormationEnv(map_size=32, n_maps=100000).pool_map(57) == small.pool_map(57)).all()


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(obstacle_density=0.1), r"0\.05, 0\.15"),
        (dict(map_size=100), "32, 64, 128, 256, 512"),
        (dict(reward_preset="R9"), "'R0', 'R1', 'R2', 'R3'"),
        (dict(map_pool="test"), "'train', 'eval'"),
        (dict(view_size=8), "odd"),
        (dict(map_size=32, formation=[(0, 0), (0, -20), (1, 0)]), "too small for a formation"),
        (dict(formation=[(0, 0), (0, 0), (1, 0)]), "distinct"),
        (dict(render_mode="human"), "rgb_array"),
        (dict(starts=[(0, 0), (0, 1), (0, 2)]), "maps="),
    ],
)
def test_bad_parameters_say_what_is_allowed(kwargs, match):
    with pytest.raises(ValueError, match=match):
        FormationEnv(**kwargs)


def test_bad_custom_maps_and_actions():
    blocked = np.zeros((5, 5), dtype=bool)
    blocked[2, :] = True
    with pytest.raises(ValueError, match="unsolvable"):
        FormationEnv(maps=[blocked])
    env = tiny_env([(0, 4), (0, 3), (1, 4)])
    with pytest.raises(ValueError, match="0..4"):
        step(env, 5, 0, 0)
    with pytest.raises(KeyError, match="agent_2"):
        env.step({"agent_0": 0, "agent_1": 0})


def test_render_rgb_array():
    env = FormationEnv(map_size=32, render_mode="rgb_array")
    env.reset(seed=0)
    image = env.render()
    assert image.dtype == np.uint8 and image.shape == (256, 256, 3)
    assert FormationEnv(map_size=32).render() is None


def test_supersuit_vec_env():
    import supersuit as ss

    env = get_env_spec("formation-32-0.15").make()
    vec = ss.pettingzoo_env_to_vec_env_v1(env)
    vec = ss.concat_vec_envs_v1(vec, 2, num_cpus=0, base_class="stable_baselines3")
    obs = vec.reset()
    assert obs.shape == (6, env.observation_space("agent_0").shape[0])
    rng = np.random.default_rng(0)
    for _ in range(40):
        obs, rew, dones, infos = vec.step(rng.integers(0, 5, size=6))
        assert obs.shape[0] == 6 and rew.shape == (6,)
    vec.close()


@pytest.mark.parametrize("density", [0.05, 0.15])
def test_expert_reaches_the_goal_on_32x32(density):
    env = FormationEnv(map_size=32, obstacle_density=density)
    expert = FormationExpert(env)
    for seed in range(5):
        info = run_episode(env, expert, seed)["infos"]["agent_0"]
        assert info["success"] == 1.0 and info["collision"] == 0.0
        assert info["makespan"] <= 2 * 32


def test_evaluation_uses_the_held_out_maps_unless_told_otherwise():
    from edrd_sb3.envs.registry import evaluation_env_kwargs

    assert evaluation_env_kwargs("formation-32-0.15") == {"map_pool": "eval"}
    assert evaluation_env_kwargs("formation-32-0.15", {"map_pool": "train", "max_steps": 9}) == {"map_pool": "train", "max_steps": 9}
    assert evaluation_env_kwargs("spread", {"N": 4}) == {"N": 4}


def test_train_scores_its_final_model_on_held_out_maps(tmp_path):
    from edrd_sb3 import train

    summary = train.main(
        ["--algo", "ppo", "--env", "formation-32-0.15", "--reward", "team", "-n", "64", "-f", str(tmp_path), "--verbose", "0",
         "--eval-freq", "0", "--final-eval-episodes", "1", "-params", "n_envs:1", "n_steps:32", "batch_size:32", "n_epochs:1"]
    )
    assert summary["final_eval_env_kwargs"] == {"map_pool": "eval"}
    # the run records the env it trained on with every default resolved, so a later default change cannot hide it
    record = yaml.safe_load((tmp_path / "ppo" / "formation-32-0.15_1" / "summary.yml").read_text(encoding="utf-8"))
    built = record["env_kwargs_resolved"]
    assert built["map_size"] == 32 and built["obstacle_density"] == 0.15 and built["park_on_goal"] is True
    assert built["map_pool"] == "train" and "maps" in built and built["maps"] is None


@pytest.mark.parametrize("maps", ["each", "drawn"])
def test_train_final_evaluation_plays_every_held_out_map_once(tmp_path, monkeypatch, maps):
    from edrd_sb3 import evaluate, train

    played = []
    reset = FormationEnv.reset

    def recording_reset(self, seed=None, options=None):
        out = reset(self, seed=seed, options=options)
        played.append((self.map_pool, self.map_index))
        return out

    monkeypatch.setattr(FormationEnv, "reset", recording_reset)
    summary = train.main(
        ["--algo", "ppo", "--env", "formation-32-0.15", "--reward", "team", "-n", "64", "-f", str(tmp_path), "--verbose", "0",
         "--eval-freq", "0", "--final-eval-episodes", "6", "--final-eval-maps", maps, "--env-kwargs", "n_maps:3",
         "-params", "n_envs:1", "n_steps:32", "batch_size:32", "n_epochs:1"]
    )
    final = [index for pool, index in played if pool == "eval"][-6:]
    assert summary["final_eval_maps"] == maps
    # drawn: the maps of episode seeds 10000..10005, not the pool in order
    assert (final == [0, 1, 2, 0, 1, 2]) == (maps == "each")
    # evaluate with the same protocol replays train's final evaluation
    again = evaluate.main(["--algo", "ppo", "--env", "formation-32-0.15", "-f", str(tmp_path), "-n", "6", "--maps", maps],
                          out=io.StringIO())
    assert again["team_return"].mean() == pytest.approx(summary["final_mean_team_return"])
    # and on the training maps (the generalisation gap in one summary)
    on_train = evaluate.main(["--algo", "ppo", "--env", "formation-32-0.15", "-f", str(tmp_path), "-n", "6", "--maps", maps,
                              "--env-kwargs", "map_pool:train"], out=io.StringIO())
    assert on_train["team_return"].mean() == pytest.approx(summary["final_train_maps_team_return"])
    record = yaml.safe_load((tmp_path / "ppo" / "formation-32-0.15_1" / "summary.yml").read_text(encoding="utf-8"))
    assert record["final_metrics"]["train_maps_success"]["mean"] == pytest.approx(on_train["success"].mean())
    assert [index for pool, index in played if pool == "train"][-6:] == ([0, 1, 2, 0, 1, 2] if maps == "each" else final)


def test_final_infos_say_how_close_an_unfinished_team_got():
    from edrd_sb3.data.recorder import run_episode
    from edrd_sb3.experts.formation_planner import FormationExpert

    env = FormationEnv(map_size=32, obstacle_density=0.05)
    solved = run_episode(env, FormationExpert(env), seed=3)["infos"]
    first = env.possible_agents[0]
    assert solved[first]["success"] == 1.0 and solved[first]["agents_on_goal"] == 3.0
    assert solved[first]["mean_goal_distance"] == 0.0

    class Stay:  # never moves: the episode runs to the time limit far from the goal
        def reset(self, env, observations, seed=None):
            pass

        def act(self, observations):
            return {a: 0 for a in observations}

    stuck = run_episode(FormationEnv(map_size=32, obstacle_density=0.05, max_steps=5), Stay(), seed=3)["infos"][first]
    assert stuck["success"] == 0.0 and stuck["agents_on_goal"] == 0.0 and stuck["mean_goal_distance"] > 10


def test_park_on_goal_keeps_an_arrived_agent_in_place():
    def first_agent_after(park, action):
        kwargs = {} if park is None else {"park_on_goal": park}  # None: the default, which parks (docs/formation.md)
        env = FormationEnv(map_size=32, obstacle_density=0.05, **kwargs)
        env.reset(seed=0)
        env._pos = [env._goal_list[0]] + list(env._pos[1:])  # agent 0 has arrived
        env.step({a: action if i == 0 else 0 for i, a in enumerate(env.possible_agents)})
        return env._pos[0], env._goal_list[0]

    moving = [a for a in range(1, 5) if first_agent_after(False, a)[0] != first_agent_after(False, a)[1]]
    assert moving, "some move must take agent 0 off its goal without parking"
    assert all(first_agent_after(park, a)[0] == first_agent_after(park, a)[1] for a in moving for park in (True, None))


def test_without_end_on_collision_a_collision_blocks_the_move_and_the_episode_goes_on():
    starts = [(0, 4), (0, 3), (1, 4)]
    env = tiny_env(starts, end_on_collision=False)
    _, rew, term, trunc, info = step(env, UP, STAY, STAY)  # border
    assert env.last_collision == "border" and not any(term.values()) and not any(trunc.values())
    assert set(rew.values()) == {-10.0} and env.positions.tolist() == [list(s) for s in starts]
    assert env.agents == AGENTS and info == {a: {} for a in AGENTS}
    _, _, term, _, _ = step(env, LEFT, RIGHT, STAY)  # swap: blocked again
    assert not any(term.values())
    # the team still has to reach the goal; the final infos count the collisions
    while env.agents:
        _, _, term, trunc, info = step(env, STAY, STAY, STAY)
    assert all(trunc.values()) and info["agent_0"]["collisions"] == 2.0 and info["agent_0"]["collision"] == 0.0
    ended = tiny_env(starts)
    _, _, _, _, info = step(ended, UP, STAY, STAY)
    assert info["agent_0"]["collisions"] == 1.0 and info["agent_0"]["collision"] == 1.0
