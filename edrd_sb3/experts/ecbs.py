"""
Enhanced conflict-based search (ECBS) for multi-agent path finding on 4-connected grids.

ECBS (Barer et al., 2014) is the bounded-suboptimal variant of CBS: both search levels are focal
searches. The low level is a space-time A* whose focal list (nodes with ``f <= w * f_min``) is
ordered by the number of conflicts with the other agents' current paths; the high level expands,
among the constraint-tree nodes with ``cost <= w * LB_min``, the one with the fewest conflicts.
The returned solution costs at most ``w`` times the optimal sum of costs.

When the expansion budget or the time limit runs out, :func:`plan_paths` falls back to prioritized
planning (agents planned one after the other, the earlier paths as hard constraints). Every plan it
returns has been checked by :func:`validate_plan`.

Everything here is pure Python + numpy; grids are boolean ``free`` arrays (``True`` = traversable),
cells are ``(row, col)`` tuples and moves are those of the formation env: stay, up, down, left, right
(the grid geometry, moves and BFS distances, lives in :mod:`edrd_sb3.envs.grid`).
"""

import heapq
import itertools
import math
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Dict, FrozenSet, List, Optional, Sequence, Set, Tuple

import numpy as np

from edrd_sb3.envs.grid import Cell, bfs_distances

Path = List[Cell]

def validate_plan(free: np.ndarray, starts: Sequence[Cell], goals: Sequence[Cell], paths: Sequence[Path]) -> None:
    """
    Check that ``paths`` solve the instance: each path starts at its start cell, ends at its goal,
    moves at most one 4-neighbour step (or waits) per time step on free cells, and no two agents share
    a cell (vertex conflict) or swap cells (edge conflict) at any time, agents waiting at their goal
    after their path ends.

    :raises ValueError: naming the first problem found
    """
    free = np.asarray(free, dtype=bool)
    height, width = free.shape
    if not (len(paths) == len(starts) == len(goals)):
        raise ValueError(f"Got {len(paths)} paths for {len(starts)} starts and {len(goals)} goals.")
    for i, path in enumerate(paths):
        if len(path) == 0:
            raise ValueError(f"Path {i} is empty.")
        if tuple(path[0]) != tuple(starts[i]) or tuple(path[-1]) != tuple(goals[i]):
            raise ValueError(f"Path {i} runs {path[0]} -> {path[-1]}, expected {starts[i]} -> {goals[i]}.")
        for t, (row, col) in enumerate(path):
            if not (0 <= row < height and 0 <= col < width) or not free[row, col]:
                raise ValueError(f"Path {i} stands on a blocked or outside cell {(row, col)} at t={t}.")
            if t and abs(row - path[t - 1][0]) + abs(col - path[t - 1][1]) > 1:
                raise ValueError(f"Path {i} jumps from {path[t - 1]} to {(row, col)} at t={t}.")
    conflict = _first_conflict([[tuple(c) for c in p] for p in paths])[1]
    if conflict is not None:
        raise ValueError(f"Paths conflict: {conflict}.")


@dataclass
class PlanResult:
    """
    A solution of :func:`plan_paths`.

    :param paths: one path per agent, all of length ``makespan + 1`` (agents wait at their goal)
    :param method: ``"ecbs"`` or ``"prioritized"`` (the fallback)
    :param sum_of_costs: sum over agents of the arrival time at the goal
    :param expansions: low-level node expansions, over both searches
    :param high_level_nodes: constraint-tree nodes expanded by ECBS
    :param seconds: wall time
    """

    paths: List[Path]
    method: str
    sum_of_costs: int
    expansions: int
    high_level_nodes: int
    seconds: float

    @property
    def makespan(self) -> int:
        return len(self.paths[0]) - 1


class _OverBudget(Exception):
    """The expansion budget or the time limit is spent."""


class _NoPath(Exception):
    """The low level proved that no path satisfies the constraints."""


@dataclass
class _Budget:
    max_expansions: int
    deadline: float
    used: int = 0

    def spend(self) -> None:
        self.used += 1
        if self.used > self.max_expansions or ((self.used & 1023) == 0 and time.perf_counter() > self.deadline):
            raise _OverBudget


@dataclass
class _Constraints:
    """Hard constraints of one agent, on padded flat cells: ``vertex`` keys are ``t * n_cells + cell``,
    ``edges`` are ``(t, from, to)`` for a move arriving at ``t``, ``blocked_from[cell]`` bans the cell
    from that time on (an earlier agent parked at its goal)."""

    vertex: FrozenSet[int] = frozenset()
    edges: FrozenSet[Tuple[int, int, int]] = frozenset()
    blocked_from: Dict[int, int] = field(default_factory=dict)


class _Grid:
    """The instance in the padded flat form the searches use."""

    def __init__(self, free: np.ndarray, starts: Sequence[Cell], goals: Sequence[Cell], heuristics) -> None:
        self.height, self.width = free.shape
        self.padded_width = self.width + 2
        self.n_cells = (self.height + 2) * self.padded_width
        self.offsets = (0, -self.padded_width, self.padded_width, -1, 1)
        self.starts = [self.flat(c) for c in starts]
        self.goals = [self.flat(c) for c in goals]
        # Per agent: h (padded, -1 = blocked/unreachable) as a list for fast scalar indexing.
        self.fit: List[List[int]] = []  # set by plan_paths when a formation guides the search
        self.h: List[List[int]] = [np.pad(np.asarray(h, dtype=np.int64), 1, constant_values=-1).ravel().tolist() for h in heuristics]
        for i, (s, h) in enumerate(zip(self.starts, self.h)):
            if h[s] < 0:
                raise ValueError(f"Agent {i} cannot reach its goal {goals[i]} from {starts[i]}: the map is unsolvable.")

    def flat(self, cell: Cell) -> int:
        return (int(cell[0]) + 1) * self.padded_width + int(cell[1]) + 1

    def cell(self, flat: int) -> Cell:
        row, col = divmod(flat, self.padded_width)
        return (row - 1, col - 1)


class _ConflictTable:
    """Where the other agents are, for the low level's conflict-count heuristic."""

    def __init__(self, grid: _Grid, paths: Sequence[Optional[List[int]]]) -> None:
        self.n_cells = grid.n_cells
        self.occupied: Dict[int, int] = defaultdict(int)  # t * n_cells + cell -> agents there (before arrival)
        self.parked: Dict[int, List[int]] = defaultdict(list)  # cell -> arrival times of agents parked there
        self.moves: Set[Tuple[int, int, int]] = set()  # (t, from, to) of the other agents' moves
        self.last_time = 0  # after this time the other agents are all parked
        for path in paths:
            if not path:
                continue
            self.last_time = max(self.last_time, len(path) - 1)
            for t, c in enumerate(path[:-1]):
                self.occupied[t * self.n_cells + c] += 1
                if path[t + 1] != c:
                    self.moves.add((t + 1, c, path[t + 1]))
            self.parked[path[-1]].append(len(path) - 1)

    def count(self, prev: int, cell: int, t: int) -> int:
        n = self.occupied.get(t * self.n_cells + cell, 0)
        for arrival in self.parked.get(cell, ()):
            n += t >= arrival
        if prev != cell and (t, cell, prev) in self.moves:
            n += 1
        return n


def _formation_fit(free: np.ndarray, formation: Sequence[Cell]) -> List[List[int]]:
    """Per agent and padded flat cell: how many formation slots are blocked when the agent stands there."""
    offsets = np.asarray(formation, dtype=np.int64)
    reach = int(np.abs(offsets[:, None, :] - offsets[None, :, :]).max())
    blocked = np.pad(~free, reach + 1, constant_values=True).astype(np.int64)
    height, width = free.shape
    fits = []
    for i in range(len(offsets)):
        fit = np.zeros((height + 2, width + 2), dtype=np.int64)
        for j in range(len(offsets)):
            if j != i:
                dr, dc = offsets[j] - offsets[i]
                fit += blocked[reach + dr : reach + dr + height + 2, reach + dc : reach + dc + width + 2]
        fits.append(fit.ravel().tolist())
    return fits


class _Guide:
    """
    The formation tie-break of one low-level search: the number of formation slots blocked around a
    cell, plus the Manhattan distance to the cell that completes the other agents' formation at
    that time (when other paths are known).
    """

    def __init__(self, grid: _Grid, agent: int, paths: Sequence[Optional[List[int]]], formation: Sequence[Cell]) -> None:
        self.fit = grid.fit[agent]
        self.padded_width = grid.padded_width
        self.slots: Optional[List[Tuple[float, float]]] = None
        others = [j for j, p in enumerate(paths) if p and j != agent]
        if others:
            horizon = max(len(paths[j]) for j in others)
            slots = np.zeros((horizon, 2))
            for j in others:
                path = paths[j] + [paths[j][-1]] * (horizon - len(paths[j]))
                slots += np.array([grid.cell(c) for c in path]) - np.asarray(formation[j])
            # +1: compare with padded (row, col)
            self.slots = [tuple(s) for s in (slots / len(others) + np.asarray(formation[agent]) + 1).tolist()]

    def deviation(self, cell: int, t: int) -> float:
        dev = float(self.fit[cell])
        if self.slots is not None:
            row, col = divmod(cell, self.padded_width)
            slot_row, slot_col = self.slots[min(t, len(self.slots) - 1)]
            dev += abs(row - slot_row) + abs(col - slot_col)
        return dev


def _guide(grid: _Grid, agent: int, paths: Sequence[Optional[List[int]]], formation) -> Optional[_Guide]:
    return None if formation is None else _Guide(grid, agent, paths, formation)


def _low_level(
    grid: _Grid,
    agent: int,
    constraints: _Constraints,
    table: Optional[_ConflictTable],
    w: float,
    budget: _Budget,
    guide: Optional[_Guide] = None,
) -> Tuple[List[int], int]:
    """
    Focal space-time A* for one agent. Focal = open nodes with ``f <= w * f_min``, ordered by
    (conflicts with ``table``, f, deeper first, formation deviation from ``guide``); an agent whose
    guide has a slot trajectory to follow (the other agents are planned) ranks the deviation before
    f instead, so it stays in formation as long as the focal bound allows.

    After the last time any constraint or other agent's move refers to, the world is static, so
    states later than that are merged per cell: the search space is finite and an infeasible
    constraint set ends in :class:`_NoPath` instead of searching for ever.

    :return: the path (padded flat cells, one per time step) and the lower bound ``f_min``
    """
    h = grid.h[agent]
    start, goal, n_cells = grid.starts[agent], grid.goals[agent], grid.n_cells
    vertex, edges, blocked_from = constraints.vertex, constraints.edges, constraints.blocked_from
    if goal in blocked_from:
        raise _NoPath  # another agent parks on our goal for ever
    goal_last = max([k // n_cells for k in vertex if k % n_cells == goal], default=-1)
    static_after = 1 + max(
        max([k // n_cells for k in vertex], default=0),
        max([e[0] for e in edges], default=0),
        max(blocked_from.values(), default=0),
        table.last_time if table is not None else 0,
    )
    follow = guide is not None and guide.slots is not None
    counter = itertools.count()
    focal: List[tuple] = []
    pending: Dict[int, List[tuple]] = defaultdict(list)  # f -> open nodes above the focal bound
    f_count: Dict[int, int] = defaultdict(int)  # f -> open nodes
    best: Dict[int, int] = {start: 0}  # state key -> fewest conflicts seen
    parent: Dict[int, int] = {}
    closed: Set[int] = set()
    f_min = h[start]
    bound = math.floor(w * f_min + 1e-9)
    n_open = 0

    def push(conflicts: int, f: int, t: int, cell: int) -> None:
        nonlocal n_open
        dev = 0.0 if guide is None else guide.deviation(cell, t)
        if follow:
            node = (conflicts, dev, f, -t, next(counter), cell)
        else:
            node = (conflicts, f, -t, dev, next(counter), cell)
        f_count[f] += 1
        n_open += 1
        if f <= bound:
            heapq.heappush(focal, node)
        else:
            pending[f].append(node)

    push(0, f_min, 0, start)
    while n_open:
        if focal:
            node = heapq.heappop(focal)
            conflicts, cell = node[0], node[5]
            f, neg_t = (node[2], node[3]) if follow else (node[1], node[2])
            f_count[f] -= 1
            n_open -= 1
            t = -neg_t
            key = min(t, static_after) * n_cells + cell
            if key in closed or best[key] < conflicts:
                continue  # a stale duplicate
            closed.add(key)
            if cell == goal and t > goal_last:
                path = [cell]
                while key in parent:
                    key = parent[key]
                    path.append(key % n_cells)
                return path[::-1], f_min
            budget.spend()
            nt = t + 1
            nt_key = min(nt, static_after) * n_cells
            for offset in grid.offsets:
                nxt = cell + offset
                hn = h[nxt]
                if hn < 0:
                    continue
                nkey = nt_key + nxt
                if nkey in closed or nkey in vertex or (nt, cell, nxt) in edges:
                    continue
                if nxt in blocked_from and nt >= blocked_from[nxt]:
                    continue
                nconf = conflicts + (table.count(cell, nxt, nt) if table is not None else 0)
                if nconf >= best.get(nkey, 1 << 60):
                    continue
                best[nkey] = nconf
                parent[nkey] = key
                push(nconf, nt + hn, nt, nxt)
        # Keep f_min the smallest open f (it never decreases: h is consistent) and refill focal.
        while n_open and not f_count.get(f_min):
            f_min += 1
        new_bound = math.floor(w * f_min + 1e-9)
        for f in range(bound + 1, new_bound + 1):
            for node in pending.pop(f, ()):
                heapq.heappush(focal, node)
        bound = max(bound, new_bound)
    raise _NoPath


def _first_conflict(paths: Sequence[Sequence]) -> Tuple[int, Optional[tuple]]:
    """
    Count vertex and edge (swap) conflicts between ``paths`` (agents wait at their last cell).

    :return: the number of conflicts and the earliest one, ``("vertex", i, j, cell, t)`` or
        ``("edge", i, j, cell_i_before, cell_i_after, t_after)``, or ``None``
    """
    horizon = max(len(p) for p in paths)
    cells = [list(p) + [p[-1]] * (horizon - len(p)) for p in paths]
    # Map every cell to an integer id so the comparisons are vectorised.
    ids: Dict = {}
    arr = np.array([[ids.setdefault(c, len(ids)) for c in p] for p in cells])
    total, first, first_t = 0, None, horizon + 1
    for i, j in itertools.combinations(range(len(paths)), 2):
        same = arr[i] == arr[j]
        swap = (arr[i, :-1] == arr[j, 1:]) & (arr[i, 1:] == arr[j, :-1]) & (arr[i, :-1] != arr[i, 1:])
        total += int(same.sum() + swap.sum())
        if same.any():
            t = int(np.argmax(same))
            if t < first_t:
                first, first_t = ("vertex", i, j, cells[i][t], t), t
        if swap.any():
            t = int(np.argmax(swap)) + 1
            if t < first_t:
                first, first_t = ("edge", i, j, cells[i][t - 1], cells[i][t], t), t
    return total, first


@dataclass
class _CTNode:
    constraints: List[_Constraints]
    paths: List[List[int]]
    lower_bounds: List[int]
    cost: int = 0
    conflicts: int = 0
    first: Optional[tuple] = None

    def evaluate(self) -> None:
        self.cost = sum(len(p) - 1 for p in self.paths)
        self.conflicts, self.first = _first_conflict(self.paths)


def _ecbs(grid: _Grid, w: float, budget: _Budget, formation) -> Tuple[List[List[int]], int]:
    n = len(grid.starts)
    root = _CTNode([_Constraints() for _ in range(n)], [None] * n, [0] * n)  # type: ignore[list-item]
    for i in range(n):
        table = _ConflictTable(grid, root.paths)
        guide = _guide(grid, i, root.paths, formation)
        root.paths[i], root.lower_bounds[i] = _low_level(grid, i, root.constraints[i], table, w, budget, guide)
    root.evaluate()
    open_nodes = [root]
    expanded = 0
    while open_nodes:
        lb_min = min(sum(node.lower_bounds) for node in open_nodes)
        focal = [node for node in open_nodes if node.cost <= w * lb_min + 1e-9]
        node = min(focal, key=lambda nd: (nd.conflicts, nd.cost))
        open_nodes.remove(node)
        expanded += 1
        if node.first is None:
            return node.paths, expanded
        kind, i, j = node.first[:3]
        if kind == "vertex":
            cell, t = node.first[3], node.first[4]
            branches = [(i, ("vertex", t * grid.n_cells + cell)), (j, ("vertex", t * grid.n_cells + cell))]
        else:
            before, after, t = node.first[3], node.first[4], node.first[5]
            branches = [(i, ("edge", (t, before, after))), (j, ("edge", (t, after, before)))]
        for agent, (ckind, value) in branches:
            old = node.constraints[agent]
            new = _Constraints(old.vertex | {value}, old.edges) if ckind == "vertex" else _Constraints(old.vertex, old.edges | {value})
            child = _CTNode(list(node.constraints), list(node.paths), list(node.lower_bounds))
            child.constraints[agent] = new
            others = [p if k != agent else None for k, p in enumerate(child.paths)]
            try:
                child.paths[agent], child.lower_bounds[agent] = _low_level(
                    grid, agent, new, _ConflictTable(grid, others), w, budget, _guide(grid, agent, others, formation)
                )
            except _NoPath:
                continue  # this branch has no solution
            child.evaluate()
            open_nodes.append(child)
    raise _NoPath


def _prioritized(grid: _Grid, budget: _Budget, w: float) -> List[List[int]]:
    """
    Plan agents one by one (every order in turn), the earlier paths as hard constraints. Each agent
    also avoids, as far as the focal bound ``w`` allows, the shortest paths of the agents still to
    be planned, so a head-on pair in a corridor is resolved by the first agent stepping aside.
    """
    n = len(grid.starts)
    shortest = [_low_level(grid, i, _Constraints(), None, 1.0, budget)[0] for i in range(n)]
    for order in itertools.permutations(range(n)):
        paths: List[Optional[List[int]]] = [None] * n
        try:
            for rank, agent in enumerate(order):
                vertex: Set[int] = set()
                edges: Set[Tuple[int, int, int]] = set()
                blocked_from: Dict[int, int] = {}
                for path in paths:
                    if path is None:
                        continue
                    for t, c in enumerate(path[:-1]):
                        vertex.add(t * grid.n_cells + c)
                        edges.add((t + 1, path[t + 1], c))  # forbids swapping with that move
                    blocked_from[path[-1]] = len(path) - 1
                cons = _Constraints(frozenset(vertex), frozenset(edges), blocked_from)
                table = _ConflictTable(grid, [shortest[j] for j in order[rank + 1 :]])
                paths[agent], _ = _low_level(grid, agent, cons, table, w, budget)
        except _NoPath:
            continue
        return paths  # type: ignore[return-value]
    raise _NoPath


def retime_for_formation(paths: Sequence[Path], formation: Sequence[Cell], max_agents: int = 6) -> List[Path]:
    """
    Re-time a plan so the team stays closer to ``formation``: keep every agent's route (its sequence
    of cells) and insert waits, step by step choosing which agents advance so the next step's
    formation loss is smallest, without conflicts and without lengthening the makespan (an agent
    whose remaining route needs all the remaining time always advances). Falls back to ``paths``
    unchanged when the greedy choice gets stuck.

    :param paths: a valid plan, all paths of one length (as :func:`plan_paths` returns them)
    :param formation: ``(row, col)`` slot offset of each agent
    :param max_agents: above this team size the ``2**n`` choices per step are not tried
    :return: the re-timed plan, same length and same routes
    """
    n = len(paths)
    if n < 2 or n > max_agents:
        return [list(p) for p in paths]
    horizon = len(paths[0]) - 1
    routes = []
    for path in paths:
        route = list(path)
        while len(route) > 1 and route[-1] == route[-2]:
            route.pop()
        routes.append(route)
    centred = np.asarray(formation, dtype=float) - np.asarray(formation, dtype=float).mean(axis=0)
    choices = list(itertools.product((1, 0), repeat=n))
    index = [0] * n
    out: List[Path] = [[route[0]] for route in routes]
    for t in range(horizon):
        here = [routes[i][index[i]] for i in range(n)]
        best, best_key = None, None
        for choice in choices:
            nxt_index = [min(index[i] + choice[i], len(routes[i]) - 1) for i in range(n)]
            if any(choice[i] and index[i] == len(routes[i]) - 1 for i in range(n)):
                continue  # already at the goal: advancing is not a choice
            if any(len(routes[i]) - 1 - nxt_index[i] > horizon - t - 1 for i in range(n)):
                continue  # would arrive after the makespan
            cells = [routes[i][nxt_index[i]] for i in range(n)]
            if len(set(cells)) < n or any(
                cells[i] == here[j] and cells[j] == here[i] and i != j for i in range(n) for j in range(n)
            ):
                continue
            pos = np.asarray(cells, dtype=float)
            loss = float(np.linalg.norm(pos - pos.mean(axis=0) - centred, axis=1).sum())
            key = (round(loss, 9), -sum(choice))
            if best_key is None or key < best_key:
                best, best_key = nxt_index, key
        if best is None:
            return [list(p) for p in paths]
        index = best
        for i in range(n):
            out[i].append(routes[i][index[i]])
    return out


def plan_paths(
    free: np.ndarray,
    starts: Sequence[Cell],
    goals: Sequence[Cell],
    w: float = 1.3,
    max_expansions: int = 200_000,
    time_limit: float = 20.0,
    fallback: bool = True,
    fallback_time_limit: float = 30.0,
    formation: Optional[Sequence[Cell]] = None,
    heuristics: Optional[Sequence[np.ndarray]] = None,
    retime: bool = True,
) -> PlanResult:
    """
    Collision-free paths for all agents, by ECBS with a prioritized-planning fallback.

    :param free: boolean grid, ``True`` where agents may stand
    :param starts: start cell of each agent
    :param goals: goal cell of each agent (distinct)
    :param w: suboptimality factor (>= 1) of both focal searches; ``w=1`` is plain CBS
    :param max_expansions: low-level expansions ECBS may spend before giving up
    :param time_limit: seconds ECBS may spend before giving up
    :param fallback: when ECBS gives up, run prioritized planning instead of raising
    :param fallback_time_limit: seconds the fallback may spend (it has no expansion cap: a tiny
        ``max_expansions`` still yields a plan)
    :param formation: optional ``(row, col)`` slot offsets, one per agent: the low level then breaks
        ties towards the cell that completes the formation of the other agents' paths
    :param retime: with ``formation``, insert waits within the makespan to keep the formation
        (:func:`retime_for_formation`)
    :param heuristics: optional goal-distance tables (:func:`bfs_distances` from each goal), reused
        when the caller already has them
    :return: a validated :class:`PlanResult`
    :raises RuntimeError: when no plan was found within the budgets
    """
    tic = time.perf_counter()
    free = np.asarray(free, dtype=bool)
    starts = [tuple(int(v) for v in c) for c in starts]
    goals = [tuple(int(v) for v in c) for c in goals]
    if len(starts) != len(goals) or not starts:
        raise ValueError(f"Need one goal per start, got {len(starts)} starts and {len(goals)} goals.")
    if len(set(starts)) != len(starts) or len(set(goals)) != len(goals):
        raise ValueError("Start cells and goal cells must each be distinct.")
    if w < 1.0:
        raise ValueError(f"The suboptimality factor w must be >= 1, got {w}.")
    if formation is not None and len(formation) != len(starts):
        raise ValueError(f"formation needs one offset per agent ({len(starts)}), got {len(formation)}.")
    if heuristics is None:
        heuristics = [bfs_distances(free, g) for g in goals]
    grid = _Grid(free, starts, goals, heuristics)
    if formation is not None:
        grid.fit = _formation_fit(free, formation)
    budget = _Budget(max_expansions, tic + time_limit)
    high_level = 0
    try:
        flat_paths, high_level = _ecbs(grid, w, budget, formation)
        method = "ecbs"
    except (_OverBudget, _NoPath):
        if not fallback:
            raise RuntimeError(
                f"ECBS found no plan within {max_expansions} expansions / {time_limit} s; "
                "raise the budget or pass fallback=True."
            ) from None
        ecbs_used = budget.used
        budget = _Budget(sys.maxsize, time.perf_counter() + fallback_time_limit)
        try:
            flat_paths = _prioritized(grid, budget, max(w, 1.5))
        except (_OverBudget, _NoPath):
            raise RuntimeError("Neither ECBS nor prioritized planning found a plan; raise the budgets.") from None
        budget.used += ecbs_used
        method = "prioritized"
    horizon = max(len(p) for p in flat_paths)
    paths = [[grid.cell(c) for c in p] + [grid.cell(p[-1])] * (horizon - len(p)) for p in flat_paths]
    validate_plan(free, starts, goals, paths)
    if formation is not None and retime:
        retimed = retime_for_formation(paths, formation)
        validate_plan(free, starts, goals, retimed)
        paths = retimed
    return PlanResult(
        paths=paths,
        method=method,
        sum_of_costs=sum(len(p) - 1 for p in flat_paths),
        expansions=budget.used,
        high_level_nodes=high_level,
        seconds=time.perf_counter() - tic,
    )
