"""WFC rules and collapse, generated worlds: tiles, boxes, height grid and navigation graph."""

import time

import mujoco
import networkx as nx
import numpy as np
import pytest

from sim.wfc import DIRECTIONS, TileRules, WFCError, collapse, learn_rules, violations
from sim.wfc_world import (
    EXAMPLES,
    FLOOR0,
    FLOOR1,
    LEVEL_HEIGHT,
    NAMES,
    RISER,
    RULES,
    STAIRS_AXIS,
    TILE_SIZE,
    WALL,
    WALL_HEIGHT,
    GeneratedWorld,
    _symmetries,
    from_text,
    to_text,
)

SEEDS = range(12)


@pytest.fixture(scope="module")
def worlds() -> list[GeneratedWorld]:
    return [GeneratedWorld.generate(s) for s in SEEDS]


# --- sim/wfc.py ----------------------------------------------------------------------------
def test_learn_rules_counts_a_2x2_example():
    # g[i, j] with i along x: g[0, 0] = 0, g[0, 1] = 1, g[1, 0] = 2, g[1, 1] = 0
    rules = learn_rules([np.array([[0, 1], [2, 0]])], ("a", "b", "c"))
    expected = np.zeros((4, 3, 3), bool)
    expected[0, 0, 2] = expected[0, 1, 0] = True  # +x: g[0, j] -> g[1, j]: (0, 2), (1, 0)
    expected[1, 2, 0] = expected[1, 0, 1] = True  # -x: the same pairs reversed
    expected[2, 0, 1] = expected[2, 2, 0] = True  # +y: g[i, 0] -> g[i, 1]: (0, 1), (2, 0)
    expected[3, 1, 0] = expected[3, 0, 2] = True  # -y
    np.testing.assert_array_equal(rules.allowed, expected)
    np.testing.assert_allclose(rules.weights, [0.5, 0.25, 0.25])  # tile 0 twice in 4 cells


def _alternating_rules() -> TileRules:
    """W (boundary, never placed), A, B: along x A -> B -> A, a row starts with A after W and
    ends with B before W; along y a column keeps its tile."""
    w, a, b = 0, 1, 2
    allowed = np.zeros((4, 3, 3), bool)
    pairs_x = [(w, a), (a, b), (b, a), (b, w)]  # left tile, right tile
    pairs_y = [(a, a), (b, b), (w, a), (w, b), (a, w), (b, w)]  # lower tile, upper tile
    for lo, hi in pairs_x:
        allowed[0, lo, hi] = allowed[1, hi, lo] = True
    for lo, hi in pairs_y:
        allowed[2, lo, hi] = allowed[3, hi, lo] = True
    return TileRules(names=("W", "A", "B"), weights=np.array([0.0, 0.5, 0.5]), allowed=allowed)


def test_collapse_finds_the_only_solution_of_a_hand_made_rule_set():
    rules = _alternating_rules()
    for seed in range(5):
        grid = collapse(rules, (4, 2), np.random.default_rng(seed), boundary=0)
        # rows along x read A B A B; both columns alike
        np.testing.assert_array_equal(grid, [[1, 1], [2, 2], [1, 1], [2, 2]])
    with pytest.raises(WFCError):  # an odd row cannot start with A and end with B
        collapse(rules, (3, 2), np.random.default_rng(0), max_restarts=3, boundary=0)


def test_violations_names_the_broken_pairs():
    rules = _alternating_rules()
    assert violations(np.array([[1, 1], [2, 2]]), rules) == []
    # [1, 1] = A right of [0, 1] = A (+x, A -> A not allowed) seen from both sides
    assert violations(np.array([[1, 1], [2, 1]]), rules) == [((0, 1), 0), ((1, 0), 2),
                                                               ((1, 1), 1), ((1, 1), 3)]


def test_generated_tiles_obey_the_learned_rules(worlds):
    for world in worlds:
        assert violations(world.tiles, RULES) == []
        # the edge cells may stand next to the wall around the world
        n = world.tiles.shape[0]
        for d, (di, dj) in enumerate(DIRECTIONS):
            edge = world.tiles[n - 1 if di > 0 else 0, :] if di else \
                world.tiles[:, n - 1 if dj > 0 else 0]
            assert RULES.allowed[d, edge, WALL].all()
    for seed in range(40, 80):  # more seeds for the rules alone
        grid = collapse(RULES, (8, 8), np.random.default_rng(seed), boundary=WALL)
        assert violations(grid, RULES) == []


# --- example maps and their symmetries -----------------------------------------------------
def test_text_maps_put_x_right_and_y_up():
    tiles = from_text("..\n#>")  # bottom row y = 0: wall at x = 0, stairs_px at x = 1
    assert tiles[0, 0] == WALL and tiles[1, 0] == NAMES.index("stairs_px")
    assert tiles[0, 1] == tiles[1, 1] == FLOOR0
    assert to_text(tiles) == "..\n#>"


def test_symmetries_turn_the_stairs_with_the_map():
    maps = {to_text(g) for g in _symmetries(from_text(".>:"))}
    # the 8 transforms of a row make 4 distinct maps, each stair rising toward its ':'
    assert maps == {".>:", ":<.", ":\n^\n.", ".\nv\n:"}


def test_examples_connect_levels_only_by_stairs_along_their_axis():
    for text in EXAMPLES:
        tiles = from_text(text)
        n, m = tiles.shape
        for (i, j), t in np.ndenumerate(tiles):
            if t in STAIRS_AXIS:
                ax, ay = STAIRS_AXIS[int(t)]
                assert tiles[i - ax, j - ay] == FLOOR0 and tiles[i + ax, j + ay] == FLOOR1
                for si, sj in ((i + ay, j + ax), (i - ay, j - ax)):  # the two sides
                    if 0 <= si < n and 0 <= sj < m:
                        assert tiles[si, sj] in (WALL, t)
            if t == FLOOR1:  # no drops: a platform meets the ground only at a stair
                for di, dj in DIRECTIONS:
                    if 0 <= i + di < n and 0 <= j + dj < m:
                        assert tiles[i + di, j + dj] not in (FLOOR0, NAMES.index("obstacle"))


# --- the world: geometry and heights -------------------------------------------------------
HAND_MAP = """
##:
.>:
.##
"""


def test_hand_map_heights_graph_and_path():
    world = GeneratedWorld.from_tiles(from_text(HAND_MAP))
    # stairs_px on tile (1, 1): tread k (k/7 of 0.45 m) spans x in [2 + (k-1) 2/7, 2 + k 2/7]
    assert world.height(np.array([2.1, 3.0])) == pytest.approx(RISER)
    assert world.height(np.array([3.0, 3.0])) == pytest.approx(4 * 0.45 / 7)  # tread 4
    assert world.height(np.array([3.9, 3.0])) == pytest.approx(LEVEL_HEIGHT)
    assert world.height(np.array([5.0, 3.0])) == pytest.approx(LEVEL_HEIGHT)  # floor1
    assert world.height(np.array([3.0, 5.0])) == pytest.approx(WALL_HEIGHT)
    assert world.height(np.array([1.0, 1.0])) == pytest.approx(0.0)
    # the border wall all around, also past the grid's end
    for p in ([-0.25, 1.0], [6.25, 3.0], [3.0, -0.25], [3.0, 6.25], [-5.0, -5.0]):
        assert world.height(np.array(p)) == pytest.approx(WALL_HEIGHT)
    # nodes i * 3 + j: floor0 (0, 0) = 0, (0, 1) = 1, stairs (1, 1) = 4, floor1 (2, 1) = 7,
    # (2, 2) = 8; the stairs join only its foot (-x) and its top (+x)
    assert sorted(world.graph.nodes) == [0, 1, 4, 7, 8]
    assert sorted(tuple(sorted(e)) for e in world.graph.edges) == [(0, 1), (1, 4), (4, 7),
                                                                    (7, 8)]
    assert world.graph.nodes[4]["z"] == pytest.approx(4 * 0.45 / 7)
    path = world.sample_path(np.random.default_rng(0), 7.9, 8.1)
    assert path is not None and path.length == pytest.approx(8.0)
    route = [0, 1, 4, 7, 8]  # up the stairs, never across the wall
    assert path.nodes in (route, route[::-1])
    np.testing.assert_allclose(path.points, world.node_xy(path.nodes))
    np.testing.assert_allclose(world.node_xy(route), [[1, 1], [1, 3], [3, 3], [5, 3], [5, 5]])
    assert world.sample_path(np.random.default_rng(0), 8.5, 20.0) is None


def test_heights_agree_with_mujoco_ray_casts(worlds):
    for world in worlds[:4]:
        spec = mujoco.MjSpec()
        world.add_to_spec(spec)
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        rng = np.random.default_rng(world.seed)
        lo, hi = world.origin, world.origin + np.array(world.heights.shape) * 0.05
        edges_x = np.array([v for b in world.boxes for v in b[:2]])
        edges_y = np.array([v for b in world.boxes for v in b[2:4]])
        checked = 0
        geomid = np.zeros(1, np.int32)
        for x, y in rng.uniform(lo, hi, (600, 2)):
            # away from box edges, where the bilinear lookup blends over one 5 cm sample
            if np.abs(edges_x - x).min() < 0.06 or np.abs(edges_y - y).min() < 0.06:
                continue
            dist = mujoco.mj_ray(model, data, np.array([x, y, 3.0]), np.array([0, 0, -1.0]),
                                 None, 1, -1, geomid)
            assert world.height(np.array([x, y])) == pytest.approx(3.0 - dist, abs=0.01)
            checked += 1
        assert checked > 200


def test_world_plugs_into_the_llc_training_model(worlds):
    from policies.llc.training.env import build_training_model

    model = build_training_model(worlds[0])
    ground = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "terrain_ground")
    assert ground == int(np.flatnonzero(model.geom_bodyid == 0)[0])  # friction is randomized
    assert model.geom_priority[ground] == 1                           # on the first world geom


def test_generation_is_deterministic_and_fast():
    a, b = GeneratedWorld.generate(7), GeneratedWorld.generate(7)
    np.testing.assert_array_equal(a.tiles, b.tiles)
    np.testing.assert_array_equal(a.heights, b.heights)
    assert a.boxes == b.boxes and sorted(a.graph.edges) == sorted(b.graph.edges)
    assert not np.array_equal(a.tiles, GeneratedWorld.generate(8).tiles)
    best = min(_timed(GeneratedWorld.generate, s) for s in range(3))
    assert best < 0.5


def _timed(f, *args) -> float:
    t = time.perf_counter()
    f(*args)
    return time.perf_counter() - t


# --- the graph: every edge drivable --------------------------------------------------------
def _tile(world: GeneratedWorld, node: int) -> int:
    return int(world.tiles[world.graph.nodes[node]["tile"]])


def test_every_edge_is_drivable(worlds):
    for world in worlds:
        g = world.graph
        assert g.number_of_edges() > 0
        for u, v in g.edges:
            a, b = np.array(g.nodes[u]["pos"]), np.array(g.nodes[v]["pos"])
            count = int(np.ceil(np.linalg.norm(b - a) / 0.05)) + 1
            line = a + np.linspace(0, 1, count)[:, None] * (b - a)
            h = world.height(line)
            assert np.abs(np.diff(h)).max() <= 0.1  # risers only
            stairs = [w for w in (u, v) if _tile(world, w) in STAIRS_AXIS]
            if not stairs:  # same-level floors: flat all along
                assert h.max() - h.min() < 1e-9
            # nothing within 0.5 m of the line stands off its height (walls, obstacles, drops)
            normal = np.array([a[1] - b[1], b[0] - a[0]]) / np.linalg.norm(b - a)
            for s in np.linspace(-0.5, 0.5, 21):
                assert np.abs(world.height(line + s * normal) - h).max() <= 0.1
            # walls and obstacles (tops above the platforms) stay 0.5 m away (box geometry)
            for x0, x1, y0, y1, top in world.boxes:
                if top > LEVEL_HEIGHT + 1e-6:
                    gap = np.maximum(np.maximum(x0 - line[:, 0], line[:, 0] - x1), 0), \
                        np.maximum(np.maximum(y0 - line[:, 1], line[:, 1] - y1), 0)
                    assert np.hypot(*gap).min() >= 0.5 - 1e-9


def test_stairs_join_levels_only_along_their_axis(worlds):
    for world in worlds:
        g = world.graph
        for u, v in g.edges:
            for s, o in ((u, v), (v, u)):
                if _tile(world, s) in STAIRS_AXIS:
                    axis = np.array(STAIRS_AXIS[_tile(world, s)])
                    step = (np.array(g.nodes[o]["pos"]) - g.nodes[s]["pos"]) / TILE_SIZE
                    # the other end is the ground at the foot or the platform at the top
                    assert (np.allclose(step, -axis) and _tile(world, o) == FLOOR0) or \
                        (np.allclose(step, axis) and _tile(world, o) == FLOOR1)
            if not any(_tile(world, w) in STAIRS_AXIS for w in (u, v)):
                assert _tile(world, u) == _tile(world, v)  # one level
                step = np.abs(np.subtract(g.nodes[u]["tile"], g.nodes[v]["tile"]))
                if step.sum() == 2:  # a diagonal passes two floors of its level
                    (i, j), (k, q) = g.nodes[u]["tile"], g.nodes[v]["tile"]
                    assert world.tiles[i, q] == world.tiles[k, j] == _tile(world, u)
        # without the stairs, no component holds both levels
        floors = g.subgraph(w for w in g if _tile(world, w) not in STAIRS_AXIS)
        for comp in nx.connected_components(floors):
            assert len({_tile(world, w) for w in comp}) == 1


def test_sampled_paths_are_graph_shortest_paths(worlds):
    found = 0
    for world in worlds:
        rng = np.random.default_rng(world.seed)
        for _ in range(5):
            path = world.sample_path(rng, 5.0, 20.0)
            if path is None:
                continue
            found += 1
            assert 5.0 <= path.length <= 20.0
            assert path.length == pytest.approx(nx.dijkstra_path_length(
                world.graph, path.nodes[0], path.nodes[-1], weight="length"))
            hops = zip(path.nodes[:-1], path.nodes[1:], strict=True)
            assert all(world.graph.has_edge(p, q) for p, q in hops)
            np.testing.assert_allclose(path.points, world.node_xy(path.nodes))
            pose = world.spawn_pose(path, rng)
            np.testing.assert_allclose(pose[:2], path.points[0])
            assert world.node_at(pose[:2]) == path.nodes[0]
    assert found >= 0.9 * 5 * len(worlds)
