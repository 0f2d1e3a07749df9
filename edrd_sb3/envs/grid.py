"""
Geometry of 4-connected grids shared by the formation env and its planner: the moves and BFS
distance tables.

Grids are boolean ``free`` arrays (``True`` = traversable), cells are ``(row, col)`` tuples.
"""

from typing import Sequence, Tuple

import numpy as np

Cell = Tuple[int, int]

# (d_row, d_col) of the 5 actions: 0 stay, 1 up, 2 down, 3 left, 4 right.
MOVES: Tuple[Cell, ...] = ((0, 0), (-1, 0), (1, 0), (0, -1), (0, 1))


def bfs_distances(free: np.ndarray, source: Cell) -> np.ndarray:
    """
    Shortest 4-connected step counts from ``source`` to every cell (one vectorised BFS).

    :param free: boolean grid, ``True`` where an agent may stand
    :param source: ``(row, col)`` of the source cell (must be free)
    :return: int32 array of the grid's shape, ``-1`` on blocked or unreachable cells
    """
    return bfs_distances_many(free, [source])[0]


def bfs_distances_many(free: np.ndarray, sources: Sequence[Cell]) -> np.ndarray:
    """
    :func:`bfs_distances` from each of ``sources``, run as one stacked BFS (the per-level numpy
    overhead is paid once for all sources).

    :return: int32 array of shape ``(len(sources), *free.shape)``
    """
    free = np.asarray(free, dtype=bool)
    if free.ndim != 2:
        raise ValueError(f"free must be a 2-D boolean grid, got shape {free.shape}.")
    height, width = free.shape
    padded_width = width + 2
    size = (height + 2) * padded_width
    # A blocked one-cell border removes every bounds check and keeps each layer's BFS in its layer.
    seen = np.ones((len(sources), height + 2, padded_width), dtype=bool)
    seen[:, 1:-1, 1:-1] = ~free
    seen = seen.ravel()
    starts = []
    for layer, (row, col) in enumerate(sources):
        row, col = int(row), int(col)
        if not (0 <= row < height and 0 <= col < width) or not free[row, col]:
            raise ValueError(f"The BFS source {(row, col)} must be a free cell inside the {height}x{width} grid.")
        starts.append(layer * size + (row + 1) * padded_width + col + 1)
    dist = np.full(seen.size, -1, dtype=np.int32)
    offsets = np.array([-padded_width, padded_width, -1, 1])
    frontier = np.array(starts, dtype=np.int64)
    seen[frontier] = True
    dist[frontier] = 0
    stamp = np.zeros(seen.size, dtype=np.int64)  # dedupes a level without sorting it
    depth = 0
    while frontier.size:
        depth += 1
        neighbours = (frontier[:, None] + offsets).ravel()
        neighbours = neighbours[~seen[neighbours]]
        order = np.arange(neighbours.size)
        stamp[neighbours] = order
        neighbours = neighbours[stamp[neighbours] == order]
        seen[neighbours] = True
        dist[neighbours] = depth
        frontier = neighbours
    return dist.reshape(len(sources), height + 2, padded_width)[:, 1:-1, 1:-1].copy()
