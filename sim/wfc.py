"""Simple-tiled Wave Function Collapse (Gumin's simple tiled model).

Rules are learned from example tile maps: tile b may sit at direction d of tile a exactly when
the examples show it there, and a tile's weight is how often the examples use it. collapse()
then repeats: pick the undecided cell of lowest Shannon entropy (ties broken by noise), choose
one of its remaining tiles at random by weight, and propagate (remove every tile a neighbour
no longer supports, until nothing changes). A cell left with no tile is a contradiction: start
over, up to max_restarts times.

Cells hold their possible tiles as int bitmasks (bit t = tile t possible), so propagation is
integer arithmetic on a small cached table instead of numpy calls per cell.
"""

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

DIRECTIONS = ((1, 0), (-1, 0), (0, 1), (0, -1))  # +x, -x, +y, -y
OPPOSITE = (1, 0, 3, 2)  # index of the reverse direction


class WFCError(RuntimeError):
    """No grid satisfies the rules (every try ran into a contradiction)."""


@dataclass(frozen=True)
class TileRules:
    names: tuple[str, ...]
    weights: np.ndarray  # (T,) relative frequency of each tile
    allowed: np.ndarray  # (4, T, T) bool: allowed[d, a, b] = tile b may sit at direction d of a
    _support: dict = field(default_factory=dict, repr=False, compare=False)

    def support(self, d: int, mask: int) -> int:
        """Bitmask of tiles allowed at direction d of a cell whose possible tiles are mask."""
        key = (d, mask)
        if key not in self._support:
            rows = [t for t in range(len(self.names)) if mask >> t & 1]
            allowed = self.allowed[d, rows].any(axis=0) if rows else np.zeros(len(self.names))
            self._support[key] = _to_mask(np.flatnonzero(allowed))
        return self._support[key]


def _to_mask(tiles: Sequence[int] | np.ndarray) -> int:
    return sum(1 << int(t) for t in tiles)


def learn_rules(examples: Sequence[np.ndarray], names: Sequence[str]) -> TileRules:
    """Adjacency (every neighbour pair seen) and weights (tile counts) of example grids."""
    t = len(names)
    allowed = np.zeros((4, t, t), bool)
    counts = np.zeros(t)
    for grid in examples:
        g = np.asarray(grid)
        counts += np.bincount(g.ravel(), minlength=t)
        for d, (di, dj) in enumerate(DIRECTIONS):
            a, b = _shifted_pairs(g, di, dj)
            allowed[d, a, b] = True
    return TileRules(names=tuple(names), weights=counts / counts.sum(), allowed=allowed)


def _shifted_pairs(g: np.ndarray, di: int, dj: int) -> tuple[np.ndarray, np.ndarray]:
    """Tiles a at [i, j] and b at [i + di, j + dj] for every pair inside the grid."""
    n, m = g.shape
    a = g[max(0, -di):n - max(0, di), max(0, -dj):m - max(0, dj)]
    b = g[max(0, di):n - max(0, -di), max(0, dj):m - max(0, -dj)]
    return a.ravel(), b.ravel()


def violations(grid: np.ndarray, rules: TileRules) -> list[tuple[tuple[int, int], int]]:
    """((i, j), d) for every cell whose neighbour at direction d is not allowed there."""
    g = np.asarray(grid)
    n, m = g.shape
    bad = []
    for i in range(n):
        for j in range(m):
            for d, (di, dj) in enumerate(DIRECTIONS):
                k, q = i + di, j + dj
                if 0 <= k < n and 0 <= q < m and not rules.allowed[d, g[i, j], g[k, q]]:
                    bad.append(((i, j), d))
    return bad


def collapse(rules: TileRules, shape: tuple[int, int], rng: np.random.Generator,
             max_restarts: int = 50, boundary: int | None = None) -> np.ndarray:
    """(n, m) tile indices obeying rules.allowed; boundary: the tile assumed all around the
    grid (its neighbours on the edge must be allowed beside it), None for no constraint."""
    for _ in range(max_restarts + 1):
        grid = _try_collapse(rules, shape, rng, boundary)
        if grid is not None:
            return grid
    raise WFCError(f"no {shape} grid after {max_restarts + 1} tries")


def _try_collapse(rules: TileRules, shape: tuple[int, int], rng: np.random.Generator,
                  boundary: int | None) -> np.ndarray | None:
    n, m = shape
    t = len(rules.names)
    weights = np.asarray(rules.weights, float)
    full = _to_mask(np.flatnonzero(weights > 0))
    wave = [[full] * m for _ in range(n)]
    entropy = np.full((n, m), np.inf)  # inf marks decided cells; argmin skips them

    def cell_entropy(mask: int) -> float:
        w = weights[[k for k in range(t) if mask >> k & 1]]
        s = w.sum()
        return float(np.log(s) - (w * np.log(w)).sum() / s)

    entropies: dict[int, float] = {}

    def set_cell(i: int, j: int, mask: int) -> None:
        wave[i][j] = mask
        if mask & (mask - 1):  # two or more tiles left
            if mask not in entropies:
                entropies[mask] = cell_entropy(mask)
            entropy[i, j] = entropies[mask]
        else:
            entropy[i, j] = np.inf

    stack: list[tuple[int, int]] = []

    def propagate() -> bool:
        while stack:
            i, j = stack.pop()
            for d, (di, dj) in enumerate(DIRECTIONS):
                k, q = i + di, j + dj
                if not (0 <= k < n and 0 <= q < m):
                    continue
                reduced = wave[k][q] & rules.support(d, wave[i][j])
                if reduced != wave[k][q]:
                    if reduced == 0:
                        return False
                    set_cell(k, q, reduced)
                    stack.append((k, q))
        return True

    for i in range(n):
        for j in range(m):
            set_cell(i, j, full)
    if boundary is not None:
        # the cells on each edge must be allowed beside the boundary tile outside it
        outside = 1 << boundary
        for d, (di, dj) in enumerate(DIRECTIONS):
            # cells whose neighbour at direction d lies outside the grid
            edge = [(i, j) for i in range(n) for j in range(m)
                    if not (0 <= i + di < n and 0 <= j + dj < m)]
            allowed_here = rules.support(OPPOSITE[d], outside)
            for i, j in edge:
                reduced = wave[i][j] & allowed_here
                if reduced == 0:
                    return None
                if reduced != wave[i][j]:
                    set_cell(i, j, reduced)
                    stack.append((i, j))
        if not propagate():
            return None

    noise = rng.random((n, m)) * 1e-6
    while True:
        scored = entropy + noise
        flat = int(np.argmin(scored))
        if not np.isfinite(scored.flat[flat]):
            break  # every cell decided
        i, j = divmod(flat, m)
        options = [k for k in range(t) if wave[i][j] >> k & 1]
        p = weights[options] / weights[options].sum()
        set_cell(i, j, 1 << options[rng.choice(len(options), p=p)])
        stack.append((i, j))
        if not propagate():
            return None
        noise = rng.random((n, m)) * 1e-6
    return np.array([[wave[i][j].bit_length() - 1 for j in range(m)] for i in range(n)])
