"""`citynav bench route`: route query times on generated street graphs of 1k, 10k, 100k nodes.

Each graph is a jittered street grid (15 m blocks) with a tenth of the streets missing and a
tenth at a reduced speed limit; every street is two directed edges, as in a site's graph. The
graph goes through the real path: written as Nav2 GeoJSON text, parsed and validated, indexed by
the Router. Queries join random node pairs of the largest connected part; figures are wall-clock
milliseconds per query (p50, p90) for the default search (A* as Dijkstra on reduced costs, in
C), plain Dijkstra (C) and networkx's pure-Python A* (on a quarter of the queries).
"""

import json
import logging
import math
import time

import numpy as np

from app.autonomy.graph import read_graph
from app.autonomy.routing import Router

log = logging.getLogger("citynav.bench.route")

SIZES = {"1k": 1_000, "10k": 10_000, "100k": 100_000}


def street_grid_doc(n_nodes: int, seed: int = 0, block: float = 15.0) -> dict:
    """A Nav2 GeoJSON street grid of about `n_nodes` nodes."""
    rng = np.random.default_rng(seed)
    side = round(math.sqrt(n_nodes))
    gx, gy = np.meshgrid(np.arange(side), np.arange(side))
    xy = np.stack([gx.ravel(), gy.ravel()], axis=1) * block
    xy = (xy + rng.normal(0.0, 0.1 * block, xy.shape)).round(3)
    features = [{"type": "Feature", "properties": {"id": i, "frame": "map"},
                 "geometry": {"type": "Point", "coordinates": xy[i].tolist()}}
                for i in range(len(xy))]
    edge_id = len(xy)
    for i in range(len(xy)):
        row, col = divmod(i, side)
        for j in ([i + 1] if col + 1 < side else []) + ([i + side] if row + 1 < side else []):
            if rng.random() < 0.1:
                continue  # a missing street
            meta = {"speed_limit": 0.5} if rng.random() < 0.1 else None
            for a, b in ((i, j), (j, i)):
                props = {"id": edge_id, "startid": a, "endid": b}
                if meta:
                    props["metadata"] = meta
                features.append({"type": "Feature", "properties": props, "geometry": {
                    "type": "LineString", "coordinates": [xy[a].tolist(), xy[b].tolist()]}})
                edge_id += 1
    return {"type": "FeatureCollection", "name": f"grid{len(xy)}", "features": features}


def _time_queries(router: Router, pairs: np.ndarray, method: str) -> np.ndarray:
    times = []
    for s, t in pairs:
        start = time.perf_counter()
        router.shortest_path(int(s), int(t), method)
        times.append(time.perf_counter() - start)
    return np.array(times) * 1e3


def run_route_bench(quick: bool = False, seed: int = 0) -> dict:
    """Figures per size: p50/p90 ms per query (Dijkstra, A*), build time, snap time."""
    import networkx as nx

    result: dict = {}
    sizes = {k: v for k, v in SIZES.items() if not (quick and v > 10_000)}
    rng = np.random.default_rng(seed)
    for key, n in sizes.items():
        log.info("bench route: building the %s graph", key)
        text = json.dumps(street_grid_doc(n, seed))
        start = time.perf_counter()
        graph, _ = read_graph(text)
        router = Router(graph)
        build_s = time.perf_counter() - start
        main = np.array(sorted(max(nx.strongly_connected_components(router.digraph), key=len)))
        queries = 20 if quick else (200 if n <= 10_000 else 40)
        pairs = rng.choice(main, size=(queries, 2))
        router.shortest_path(int(pairs[0, 0]), int(pairs[0, 1]))  # build the CSR once
        astar = _time_queries(router, pairs, "astar")
        dij = _time_queries(router, pairs, "dijkstra")
        nx_astar = _time_queries(router, pairs[: max(5, queries // 4)], "networkx")
        points = rng.uniform(router.xy.min(0), router.xy.max(0), (200, 2))
        start = time.perf_counter()
        for x, y in points:
            router.nearest_node(x, y)
        snap_us = (time.perf_counter() - start) / len(points) * 1e6
        result.update({
            f"nodes_{key}": len(graph.nodes), f"edges_{key}": len(graph.edges),
            f"p50_ms_{key}": round(float(np.percentile(astar, 50)), 4),
            f"p90_ms_{key}": round(float(np.percentile(astar, 90)), 4),
            f"dijkstra_p50_ms_{key}": round(float(np.percentile(dij, 50)), 4),
            f"networkx_astar_p50_ms_{key}": round(float(np.percentile(nx_astar, 50)), 4),
            f"build_s_{key}": round(build_s, 3), f"snap_us_{key}": round(snap_us, 2),
            f"queries_{key}": queries})
        log.info("bench route %s: p50 %.3f ms", key, result[f"p50_ms_{key}"])
    result["method"] = "astar: Dijkstra on A*-reduced costs (scipy.sparse.csgraph, C)"
    return result
