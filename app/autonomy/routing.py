"""Routes on the navigation graph: shortest paths, snapping to nodes, closed edges, ETA.

The graph is held as a `networkx.DiGraph` (one arc per node pair: the cheapest open edge) with
the Nav2 edge cost as `weight`. Searches (`METHODS`):

- `"astar"` (default): A* with a Euclidean heuristic h scaled by the smallest cost per metre of
  any edge, which keeps it admissible and consistent whatever the speed limits, penalties and
  fixed costs are. It runs as Dijkstra in C (`scipy.sparse.csgraph`) on the reduced costs
  w(u, v) - h(u) + h(v) >= 0, which settles the nodes in the same order as A*;
- `"dijkstra"`: plain Dijkstra, the same C search on the costs themselves;
- `"networkx"`: `networkx.astar_path` with the same heuristic, in pure Python (a reference).

The C searches stop at a cost bound guessed from the straight-line distance (`DETOUR`); when
the goal lies beyond it the search is repeated with a doubled bound, at last with none. The
answer is exact either way; the bound only saves settling the far side of the graph. The CSR
copy of the graph is rebuilt only when edges are closed or reopened.

Points are snapped to the nearest node with a KD-tree; lat/lon go through the site's origin
first (`GeoOrigin.to_map`).
"""

import math
from collections.abc import Sequence
from dataclasses import dataclass

import networkx as nx
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from app.autonomy.graph import NavGraph

METHODS = ("astar", "dijkstra", "networkx")
DETOUR = 1.4  # route length over straight-line distance, for the first search bound (generous)


class NoRoute(LookupError):
    """No path joins the two nodes (with the edges closed now)."""


@dataclass(frozen=True)
class Route:
    """A path through the graph: `edges[i]` leads from `nodes[i]` to `nodes[i + 1]`."""

    nodes: tuple[int, ...]
    edges: tuple[int, ...]
    points: tuple[tuple[float, float], ...]
    edge_lengths: tuple[float, ...]
    edge_costs: tuple[float, ...]
    edge_unit_times: tuple[float, ...]
    """Seconds each edge takes at 1 m/s full speed, at the edge's speed-limit fraction."""

    @property
    def length_m(self) -> float:
        return float(sum(self.edge_lengths))

    @property
    def cost(self) -> float:
        return float(sum(self.edge_costs))

    def eta_s(self, speed_mps: float) -> float:
        """Travel time at a nominal full speed (m/s)."""
        return float(sum(self.edge_unit_times)) / speed_mps

    def then(self, other: "Route") -> "Route":
        """This route followed by `other`, which must start where this one ends."""
        if other.nodes[0] != self.nodes[-1]:
            raise ValueError("routes do not join")
        return Route(self.nodes + other.nodes[1:], self.edges + other.edges,
                     self.points + other.points[1:], self.edge_lengths + other.edge_lengths,
                     self.edge_costs + other.edge_costs,
                     self.edge_unit_times + other.edge_unit_times)


@dataclass(frozen=True)
class _Arc:
    edge_id: int
    weight: float
    length: float
    unit_speed_time: float


class Router:
    """Shortest routes on one graph, with edges that can be closed and reopened at run time."""

    def __init__(self, graph: NavGraph):
        self.ids = np.array(sorted(graph.nodes), dtype=np.int64)
        self.index = {int(n): i for i, n in enumerate(self.ids)}
        self.xy = np.array([(graph.nodes[n].x, graph.nodes[n].y) for n in self.ids],
                           dtype=float).reshape(-1, 2)
        self._pos = {int(n): (float(x), float(y)) for n, (x, y) in zip(self.ids, self.xy,
                                                                         strict=True)}
        self._tree = cKDTree(self.xy) if len(self.ids) else None
        self._arcs: dict[tuple[int, int], list[_Arc]] = {}
        self._pairs_of_edge: dict[int, set[tuple[int, int]]] = {}
        for edge in graph.edges:
            if edge.start == edge.end:
                continue
            a, b = graph.nodes[edge.start], graph.nodes[edge.end]
            length = math.hypot(b.x - a.x, b.y - a.y)
            speed = float(edge.metadata.get("speed_limit", 1.0))
            arc = _Arc(edge.id, graph.cost(edge), length, length / speed)
            self._arcs.setdefault((edge.start, edge.end), []).append(arc)
            self._pairs_of_edge.setdefault(edge.id, set()).add((edge.start, edge.end))
        self._closed: set[int] = set()
        self._best: dict[tuple[int, int], _Arc] = {}  # the arc each DiGraph edge stands for
        self.digraph = nx.DiGraph()
        self.digraph.add_nodes_from(int(n) for n in self.ids)
        for pair in self._arcs:
            self._refresh_pair(pair)
        ratios = [a.weight / a.length for arcs in self._arcs.values() for a in arcs
                  if a.length > 0]
        self.heuristic_scale = max(0.0, min(ratios, default=0.0))
        self.median_cost_per_m = float(np.median(ratios)) if ratios else 1.0
        self._csr: csr_matrix | None = None
        self._csr_rows = np.zeros(0, dtype=np.int32)

    # --- closures ---------------------------------------------------------------------------

    @property
    def closed_edges(self) -> frozenset[int]:
        return frozenset(self._closed)

    def close_edge(self, edge_id: int) -> None:
        """Take an edge out of routing (e.g. found blocked) until it is reopened."""
        self._set_closed(edge_id, True)

    def reopen_edge(self, edge_id: int) -> None:
        self._set_closed(edge_id, False)

    def _set_closed(self, edge_id: int, closed: bool) -> None:
        if edge_id not in self._pairs_of_edge:
            raise KeyError(f"no edge {edge_id}")
        if closed:
            self._closed.add(edge_id)
        else:
            self._closed.discard(edge_id)
        for pair in self._pairs_of_edge[edge_id]:
            self._refresh_pair(pair)
        self._csr = None

    def _refresh_pair(self, pair: tuple[int, int]) -> None:
        open_arcs = [a for a in self._arcs[pair] if a.edge_id not in self._closed]
        if not open_arcs:
            if self._best.pop(pair, None) is not None:
                self.digraph.remove_edge(*pair)
            return
        best = min(open_arcs, key=lambda a: a.weight)
        self._best[pair] = best
        self.digraph.add_edge(*pair, weight=best.weight)

    # --- snapping -----------------------------------------------------------------------------

    def nearest_node(self, x: float, y: float) -> tuple[int, float]:
        """The node closest to a map point and its distance (m)."""
        if self._tree is None:
            raise NoRoute("the graph has no nodes")
        distance, i = self._tree.query((x, y))
        return int(self.ids[i]), float(distance)

    def position(self, node_id: int) -> tuple[float, float]:
        return self._pos[node_id]

    # --- search -------------------------------------------------------------------------------

    def shortest_path(self, source: int, target: int, method: str = "astar") -> Route:
        """The cheapest route from `source` to `target`; raises NoRoute or KeyError."""
        for node in (source, target):
            if node not in self.index:
                raise KeyError(f"no node {node}")
        if method not in METHODS:
            raise ValueError(f"unknown method {method!r}; use one of {METHODS}")
        nodes = self._networkx(source, target) if method == "networkx" else self._search(
            source, target, astar=method == "astar")
        return self._route(nodes)

    def route_through(self, stops: Sequence[int], method: str = "astar") -> Route:
        """One route visiting `stops` in order (legs joined end to end)."""
        if not stops:
            raise ValueError("a route needs at least one stop")
        route = self._route([stops[0]])
        for a, b in zip(stops, stops[1:], strict=False):
            route = route.then(self.shortest_path(a, b, method))
        return route

    def _search(self, source: int, target: int, astar: bool) -> list[int]:
        s, t = self.index[source], self.index[target]
        matrix = self._matrix()
        straight = float(np.hypot(*(self.xy[t] - self.xy[s])))
        scale = self.heuristic_scale if astar else 0.0
        if scale > 0:
            # Reduced costs: Dijkstra on them settles nodes in A*'s order.
            h = scale * np.hypot(self.xy[:, 0] - self.xy[t, 0], self.xy[:, 1] - self.xy[t, 1])
            reduced = matrix.data + h[matrix.indices] - h[self._csr_rows]
            np.maximum(reduced, 0.0, out=reduced)  # rounding only: h is consistent
            matrix = csr_matrix((reduced, matrix.indices, matrix.indptr), shape=matrix.shape)
        # A first bound on the (reduced) cost of the route, doubled until the goal is inside.
        bound = max(DETOUR * self.median_cost_per_m - scale, 0.4 * self.median_cost_per_m)
        bound = bound * straight + 1.0
        for limit in (bound, 3 * bound, np.inf):
            dist, pred = dijkstra(matrix, indices=s, return_predecessors=True, limit=limit)
            if np.isfinite(dist[t]):
                break
        else:
            raise NoRoute(f"no route from node {source} to node {target}")
        path = [t]
        while path[-1] != s:
            path.append(int(pred[path[-1]]))
        return [int(self.ids[i]) for i in reversed(path)]

    def _networkx(self, source: int, target: int) -> list[int]:
        pos, scale = self._pos, self.heuristic_scale

        def heuristic(u: int, v: int) -> float:
            (ux, uy), (vx, vy) = pos[u], pos[v]
            return scale * math.hypot(ux - vx, uy - vy)

        try:
            return nx.astar_path(self.digraph, source, target, heuristic, weight="weight")
        except nx.NetworkXNoPath:
            raise NoRoute(f"no route from node {source} to node {target}") from None

    def _matrix(self) -> csr_matrix:
        if self._csr is None:
            n = len(self.ids)
            rows, cols, weights = [], [], []
            for u, v, w in self.digraph.edges(data="weight"):
                rows.append(self.index[u])
                cols.append(self.index[v])
                weights.append(w)
            csr = csr_matrix((np.array(weights, dtype=float),
                              (np.array(rows, dtype=np.int32), np.array(cols, dtype=np.int32))),
                             shape=(n, n))
            csr.sort_indices()
            self._csr_rows = np.repeat(np.arange(n, dtype=np.int32), np.diff(csr.indptr))
            self._csr = csr
        return self._csr

    def _route(self, nodes: list[int]) -> Route:
        arcs = [self._best[pair] for pair in zip(nodes, nodes[1:], strict=False)]
        return Route(tuple(nodes), tuple(a.edge_id for a in arcs),
                     tuple(self._pos[n] for n in nodes), tuple(a.length for a in arcs),
                     tuple(a.weight for a in arcs), tuple(a.unit_speed_time for a in arcs))
