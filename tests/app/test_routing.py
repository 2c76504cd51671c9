"""Routing: hand-computed routes on the square graph, and agreement with an independent
all-pairs computation (Floyd-Warshall over the raw GeoJSON) on random graphs."""

import json
import math

import numpy as np
import pytest

from app.autonomy.graph import read_graph
from app.autonomy.routing import NoRoute, Router
from tests.navsite import DIAGONAL, SIDE_34, edge_feature, node_feature, square_graph_doc


@pytest.fixture
def router() -> Router:
    return Router(read_graph(json.dumps(square_graph_doc()))[0])


@pytest.mark.parametrize("method", ["astar", "dijkstra", "networkx"])
def test_square_routes_by_hand(router, method):
    route = router.shortest_path(1, 3, method)
    assert route.nodes == (1, 2, 3) and route.edges == (100, 102)
    assert route.length_m == pytest.approx(20.0) and route.cost == pytest.approx(20.0)
    back = router.shortest_path(3, 1, method)  # 3->2->1 = 20 beats 3->4->1 = 10.05 + 11
    assert back.nodes == (3, 2, 1)
    assert router.shortest_path(4, 4, method).nodes == (4,)
    with pytest.raises(NoRoute):
        router.shortest_path(5, 1, method)  # 5 is a dead end
    with pytest.raises(KeyError):
        router.shortest_path(1, 77, method)


@pytest.mark.parametrize("method", ["astar", "dijkstra", "networkx"])
def test_closing_and_reopening_edges_replans(router, method):
    router.close_edge(100)  # 1->2
    route = router.shortest_path(1, 3, method)
    assert route.nodes == (1, 4, 3) and route.length_m == pytest.approx(11 + SIDE_34)
    router.close_edge(106)  # 4->1 ... not on the way: same route
    assert router.shortest_path(1, 3, method).nodes == (1, 4, 3)
    router.close_edge(107)  # 1->4: only the slow diagonal is left
    slow = router.shortest_path(1, 3, method)
    assert slow.nodes == (1, 3) and slow.edges == (200,)
    assert slow.length_m == pytest.approx(DIAGONAL) and slow.cost == pytest.approx(2 * DIAGONAL)
    assert slow.eta_s(1.0) == pytest.approx(2 * DIAGONAL)  # half speed on that edge
    router.close_edge(200)
    with pytest.raises(NoRoute):
        router.shortest_path(1, 3, method)
    for edge in (100, 106, 107, 200):
        router.reopen_edge(edge)
    assert router.shortest_path(1, 3, method).nodes == (1, 2, 3)
    assert router.closed_edges == frozenset()
    with pytest.raises(KeyError):
        router.close_edge(12345)


def test_parallel_edges_take_the_cheapest_open_one():
    doc = square_graph_doc()
    nodes = {1: (0.0, 0.0), 2: (10.0, 0.0)}
    doc["features"].append(edge_feature(300, 1, 2, nodes, metadata={"penalty": 4}))
    doc["features"].append(edge_feature(301, 1, 2, nodes, cost=2.0, overridable=False))
    router = Router(read_graph(json.dumps(doc))[0])
    assert router.shortest_path(1, 2).edges == (301,)
    router.close_edge(301)
    assert router.shortest_path(1, 2).edges == (100,)
    router.close_edge(100)
    assert router.shortest_path(1, 2).cost == pytest.approx(14.0)


def test_route_through_stops_and_snapping(router):
    route = router.route_through([4, 2, 5])
    assert route.nodes == (4, 3, 2, 5)  # 4-3-2 = 10.05 + 10 beats 4-1-2 = 11 + 10
    assert route.length_m == pytest.approx(SIDE_34 + 10 + 10)
    assert router.nearest_node(9.0, 8.5) == (3, pytest.approx(math.hypot(1, 1.5)))
    assert router.nearest_node(100.0, 0.0)[0] == 5


def test_eta_uses_speed_limits(router):
    route = router.shortest_path(1, 3)
    assert route.eta_s(2.0) == pytest.approx(10.0)


def random_graph_doc(rng: np.random.Generator, n: int) -> dict:
    xy = rng.uniform(0, 100, (n, 2)).round(2)
    nodes = {i: tuple(xy[i]) for i in range(n)}
    features = [node_feature(i, *nodes[i]) for i in range(n)]
    edge_id = 1000
    for _ in range(3 * n):
        a, b = (int(v) for v in rng.integers(0, n, 2))
        props = {}
        kind = rng.integers(0, 4)
        if kind == 1:
            props["metadata"] = {"speed_limit": float(rng.uniform(0.2, 1.5))}
        elif kind == 2:
            props["metadata"] = {"penalty": float(rng.uniform(0, 20))}
        elif kind == 3:
            props.update(cost=float(rng.uniform(0, 80)), overridable=bool(rng.integers(0, 2)))
        features.append(edge_feature(edge_id, a, b, nodes, **props))
        edge_id += 1
    return {"type": "FeatureCollection", "features": features}


def floyd_warshall(doc: dict) -> np.ndarray:
    """All-pairs costs straight from the GeoJSON, with Nav2's cost rules written out again."""
    pos = {f["properties"]["id"]: f["geometry"]["coordinates"] for f in doc["features"]
           if f["geometry"]["type"] == "Point"}
    n = len(pos)
    dist = np.full((n, n), np.inf)
    np.fill_diagonal(dist, 0.0)
    for f in doc["features"]:
        p = f["properties"]
        if f["geometry"]["type"] == "Point" or p["startid"] == p["endid"]:
            continue
        if p.get("overridable", True) is False and "cost" in p:
            cost = p["cost"]
        else:
            meta = p.get("metadata", {})
            (ax, ay), (bx, by) = pos[p["startid"]], pos[p["endid"]]
            cost = math.hypot(bx - ax, by - ay) / meta.get("speed_limit", 1) + meta.get(
                "penalty", 0)
        dist[p["startid"], p["endid"]] = min(dist[p["startid"], p["endid"]], cost)
    for k in range(n):
        dist = np.minimum(dist, dist[:, k:k + 1] + dist[k:k + 1, :])
    return dist


def test_routes_equal_an_independent_shortest_path_on_random_graphs(tmp_path):
    rng = np.random.default_rng(3)
    for trial in range(3):
        doc = random_graph_doc(rng, 40)
        path = tmp_path / f"g{trial}.geojson"
        path.write_text(json.dumps(doc))
        expected = floyd_warshall(doc)
        router = Router(read_graph(path.read_text())[0])
        for s, t in rng.integers(0, 40, (60, 2)):
            s, t = int(s), int(t)
            for method in ("astar", "dijkstra", "networkx"):
                if not np.isfinite(expected[s, t]):
                    with pytest.raises(NoRoute):
                        router.shortest_path(s, t, method)
                    continue
                route = router.shortest_path(s, t, method)
                assert route.cost == pytest.approx(expected[s, t], rel=1e-9, abs=1e-9)
                assert route.nodes[0] == s and route.nodes[-1] == t
