"""ECBS: plan validity on random maps, conflict resolution, the fallback, validation, the expert."""

from collections import deque

import numpy as np
import pytest
from scipy import ndimage
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from edrd_sb3.envs.formation import FormationEnv
from edrd_sb3.experts.base import Expert
from edrd_sb3.envs.grid import MOVES, bfs_distances
from edrd_sb3.experts.ecbs import plan_paths, retime_for_formation, validate_plan
from edrd_sb3.experts.formation_planner import FormationExpert


def reference_bfs(free: np.ndarray, source) -> np.ndarray:
    dist = np.full(free.shape, -1)
    dist[source] = 0
    queue = deque([source])
    while queue:
        r, c = queue.popleft()
        for nr, nc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            if 0 <= nr < free.shape[0] and 0 <= nc < free.shape[1] and free[nr, nc] and dist[nr, nc] < 0:
                dist[nr, nc] = dist[r, c] + 1
                queue.append((nr, nc))
    return dist


@st.composite
def instances(draw):
    """A random small map with 2-4 agents whose starts and goals share one free component."""
    height, width = draw(st.integers(4, 10)), draw(st.integers(4, 10))
    seed = draw(st.integers(0, 2**31 - 1))
    density = draw(st.sampled_from([0.0, 0.1, 0.2, 0.3]))
    n_agents = draw(st.integers(2, 4))
    rng = np.random.default_rng(seed)
    free = rng.random((height, width)) >= density
    cells = np.argwhere(free)
    anchor = tuple(cells[rng.integers(len(cells))])
    component = np.argwhere(reference_bfs(free, anchor) >= 0)
    if len(component) < 2 * n_agents + 2:  # leave room to manoeuvre
        free[:] = True
        component = np.argwhere(free)
    picks = rng.choice(len(component), size=2 * n_agents, replace=False)
    chosen = [tuple(int(v) for v in component[k]) for k in picks]
    return free, chosen[:n_agents], chosen[n_agents:]


def test_plans_are_valid_on_random_maps():
    """Whatever comes back is a valid plan, and nearly every instance gets one; a tight instance may
    instead raise a clear RuntimeError (MAPF is hard in narrow corridors and prioritized planning is
    incomplete), but a planner that gave up everywhere fails here."""
    found = []

    @given(instance=instances(), w=st.sampled_from([1.0, 1.3, 2.0]), formation=st.booleans())
    @settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    def check(instance, w, formation):
        free, starts, goals = instance
        offsets = [(0, -i) for i in range(len(starts))] if formation else None
        try:
            result = plan_paths(
                free, starts, goals, w=w, max_expansions=5_000, time_limit=0.5, fallback_time_limit=0.5, formation=offsets
            )
        except RuntimeError as error:
            assert "raise the budgets" in str(error)
            found.append(False)
            return
        validate_plan(free, starts, goals, result.paths)  # plan_paths validated too; check independently
        assert len({len(p) for p in result.paths}) == 1
        singles = [reference_bfs(free, g)[s] for s, g in zip(starts, goals)]
        assert result.sum_of_costs >= sum(singles)
        assert result.method in ("ecbs", "prioritized")
        found.append(True)

    check()
    assert found and sum(found) >= 0.9 * len(found), f"plans found for only {sum(found)} of {len(found)} instances"


def test_ecbs_solves_roomy_random_maps():
    rng = np.random.default_rng(1)
    solved = 0
    for _ in range(40):
        size = int(rng.integers(8, 13))
        free = rng.random((size, size)) >= 0.15
        labels, _ = ndimage.label(free)
        largest = np.argmax(np.bincount(labels.ravel())[1:]) + 1
        cells = np.argwhere(labels == largest)
        picks = rng.choice(len(cells), size=6, replace=False)
        chosen = [tuple(int(v) for v in cells[k]) for k in picks]
        result = plan_paths(free, chosen[:3], chosen[3:], max_expansions=20_000, time_limit=2.0)
        validate_plan(free, chosen[:3], chosen[3:], result.paths)
        solved += result.method == "ecbs"
    assert solved >= 36  # ECBS itself, not only the fallback, handles nearly all of them


@given(instance=instances())
@settings(max_examples=30, deadline=None)
def test_bfs_matches_a_plain_queue_bfs(instance):
    free, starts, _ = instance
    np.testing.assert_array_equal(bfs_distances(free, starts[0]), reference_bfs(free, starts[0]))


def corridor():
    """Two agents swap ends of a corridor with one side pocket: they must meet and pass."""
    free = np.zeros((2, 7), dtype=bool)
    free[0, :] = True
    free[1, 3] = True
    return free, [(0, 0), (0, 6)], [(0, 6), (0, 0)]


def test_ecbs_resolves_head_on_conflicts():
    free, starts, goals = corridor()
    result = plan_paths(free, starts, goals, w=1.0)
    assert result.method == "ecbs" and result.high_level_nodes > 1
    validate_plan(free, starts, goals, result.paths)
    assert any(cell == (1, 3) for path in result.paths for cell in path)  # someone uses the pocket


def test_bounded_suboptimality_on_open_grid():
    free = np.ones((8, 8), dtype=bool)
    starts, goals = [(0, 0), (0, 7), (7, 0)], [(7, 7), (7, 0), (0, 7)]
    optimum_lb = sum(reference_bfs(free, g)[s] for s, g in zip(starts, goals))
    for w in (1.0, 1.5):
        result = plan_paths(free, starts, goals, w=w)
        assert result.method == "ecbs" and result.sum_of_costs <= w * optimum_lb + 2  # + waits at crossings


def test_fallback_returns_valid_plans_when_over_budget():
    # Formation-style instances (the fallback's job). Prioritized planning is incomplete: it cannot
    # do the corridor above, where only ECBS' branching finds who steps aside.
    rng = np.random.default_rng(0)
    for _ in range(10):
        grid = rng.random((16, 16)) >= 0.15
        grid[:2, -2:] = grid[-2:, :2] = True
        starts, goals = [(0, 15), (0, 14), (1, 15)], [(14, 1), (14, 0), (15, 1)]
        if min(reference_bfs(grid, g)[s] for s, g in zip(starts, goals)) < 0:
            continue
        result = plan_paths(grid, starts, goals, max_expansions=5)
        assert result.method == "prioritized"
        validate_plan(grid, starts, goals, result.paths)


def test_without_fallback_an_exhausted_budget_raises():
    free, starts, goals = corridor()
    with pytest.raises(RuntimeError, match="fallback=True"):
        plan_paths(free, starts, goals, max_expansions=1, fallback=False)


def test_bad_instances_raise_clear_errors():
    free = np.ones((3, 3), dtype=bool)
    with pytest.raises(ValueError, match="distinct"):
        plan_paths(free, [(0, 0), (0, 0)], [(2, 2), (2, 1)])
    with pytest.raises(ValueError, match="w must be >= 1"):
        plan_paths(free, [(0, 0)], [(2, 2)], w=0.5)
    walled = free.copy()
    walled[1, :] = False
    with pytest.raises(ValueError, match="unsolvable"):
        plan_paths(walled, [(0, 0)], [(2, 2)])


@pytest.mark.parametrize(
    "paths, match",
    [
        ([[(0, 0), (0, 1)], [(0, 2), (0, 1), (0, 0)]], "conflict"),  # swap
        ([[(0, 0), (0, 1)], [(0, 2), (0, 1)]], "conflict"),  # vertex
        ([[(0, 0), (1, 1)], [(0, 2), (0, 2)]], "jumps"),
        ([[(0, 0), (1, 0)], [(0, 2), (0, 2)]], "blocked"),
        ([[(0, 1), (0, 0)], [(0, 2), (0, 2)]], "expected"),
    ],
)
def test_validate_plan_catches_bad_plans(paths, match):
    free = np.ones((2, 3), dtype=bool)
    free[1, 0] = False
    starts, goals = [(0, 0), (0, 2)], [p[-1] for p in paths]
    if match == "expected":
        starts = [(0, 0), (0, 2)]
    with pytest.raises(ValueError, match=match):
        validate_plan(free, starts, goals, paths)


def test_parked_agent_blocks_later_passers():
    # agent_1 parks on (0, 1) early; agent_0 must not walk through it afterwards.
    free = np.ones((2, 3), dtype=bool)
    result = plan_paths(free, [(0, 0), (1, 1)], [(0, 2), (0, 1)])
    validate_plan(free, [(0, 0), (1, 1)], [(0, 2), (0, 1)], result.paths)


def test_expert_interface_replays_and_replans():
    env = FormationEnv(map_size=32, obstacle_density=0.15)
    obs, _ = env.reset(seed=2)
    expert = FormationExpert(env)
    assert isinstance(expert, Expert)
    with pytest.raises(RuntimeError, match="reset"):
        expert.act(obs)
    expert.reset(env, obs, seed=2)
    paths = expert.plan.paths
    assert len(paths) == 3 and all(len(path) == expert.plan.makespan + 1 for path in paths)
    actions = expert.act(obs)
    for i, agent in enumerate(env.possible_agents):  # the first action is the plan's first move
        assert tuple(np.add(paths[i][0], MOVES[actions[agent]])) == tuple(paths[i][1])
    obs, *_ = env.step(actions)
    obs, *_ = env.step({a: 0 for a in env.agents})  # knock the team off its plan: the expert replans
    while env.agents:
        obs, _, _, _, infos = env.step(expert.act(obs))
    assert infos["agent_0"]["success"] == 1.0
    # the expert stays once at the goal
    assert set(expert.act({a: None for a in env.possible_agents}).values()) == {0}


def test_retiming_waits_for_a_lagging_agent_without_lengthening_the_plan():
    free = np.ones((4, 6), dtype=bool)
    formation = [(0, 0), (0, -1)]
    # agent_1 takes a detour (down and back up), agent_0 goes straight and would run ahead.
    paths = [
        [(0, 5), (0, 4), (0, 3), (0, 2), (0, 2), (0, 2)],
        [(0, 4), (1, 4), (1, 3), (1, 2), (1, 1), (0, 1)],
    ]
    starts, goals = [(0, 5), (0, 4)], [(0, 2), (0, 1)]
    validate_plan(free, starts, goals, paths)
    retimed = retime_for_formation(paths, formation)
    validate_plan(free, starts, goals, retimed)
    assert len(retimed[0]) == len(paths[0])
    assert [c for k, c in enumerate(retimed[0]) if k == 0 or c != retimed[0][k - 1]] == [(0, 5), (0, 4), (0, 3), (0, 2)]

    def loss(plan):
        return sum(abs(a[1] - b[1] - 1) + abs(a[0] - b[0]) for a, b in zip(*plan))

    assert loss(retimed) < loss(paths)


def test_formation_guided_plans_keep_the_team_together():
    env = FormationEnv(map_size=64, obstacle_density=0.05)
    losses = []
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        expert = FormationExpert(env)
        expert.reset(env, obs)
        while env.agents:
            obs, _, _, _, infos = env.step(expert.act(obs))
        assert infos["agent_0"]["success"] == 1.0
        losses.append(infos["agent_0"]["formation_loss"])
    assert np.mean(losses) < 1.0
