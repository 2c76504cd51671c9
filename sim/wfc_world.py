"""Generated navigation worlds: WFC tile maps -> boxes, a height grid and a navigation graph.

A world is an N x N grid of 2 m tiles collapsed by sim.wfc from rules learned on the hand-drawn
EXAMPLES (and their rotations and mirror images), inside a thin wall that keeps robots in.
Tiles: floor0 (ground), floor1 (a platform LEVEL_HEIGHT up), wall, obstacle (ground with one
random box on it, a robot may or may not squeeze past), and stairs rising toward +x, -x, +y, -y.
Sizes stay inside what the committed LLC measurably handles: LEVEL_HEIGHT is above its step-up
and step-down limits, so levels connect only by stairs, whose risers stay under its 0.067 m
stair limit (policies/llc/policy.py capabilities()).

MuJoCo geometry is a ground plane plus boxes only (heightfield collisions cost ~3x more). The
height grid is rasterized from the same boxes, so a lookup equals what a ray cast would see.
The graph has a node per walkable tile centre and an edge wherever the LLC can drive the
straight line between two centres; every edge is checked on the height grid.
"""

from dataclasses import dataclass

import mujoco
import networkx as nx
import numpy as np

from sim.height_grid import bilinear
from sim.robot import constants as rc
from sim.wfc import TileRules, collapse, learn_rules

TILE_SIZE = 2.0  # m
LEVEL_HEIGHT = 0.45  # m, above the LLC's 0.40 m step-down and 0.167 m step-up
RISERS = 7  # 0.0643 m each, under the LLC's 0.067 m stair limit
RISER = LEVEL_HEIGHT / RISERS
TREAD = TILE_SIZE / RISERS  # 0.286 m
WALL_HEIGHT = 1.0  # m
BORDER = 0.5  # m, thickness of the wall around the tile grid
OBSTACLE_WIDTH = (0.4, 1.2)  # m, each side of an obstacle tile's box
OBSTACLE_HEIGHT = (0.5, 1.0)  # m
HEIGHT_RESOLUTION = 0.05  # m per height grid sample
FRICTION = (0.8, 0.02, 0.002)  # as the LLC's training terrain, priority 1 (its friction wins)
GROUND_DEPTH = 0.1  # m, boxes reach below the plane so no seam shows at their foot

# edge checks, on the straight line between node centres sampled every <= 5 cm
EDGE_SAMPLE = 0.05  # m
MAX_EDGE_STEP = 0.1  # m, largest height change between neighbouring samples (risers only)
EDGE_CLEARANCE = 0.5  # m to each side of the line at the line's own height
CLEARANCE_TOLERANCE = 0.1  # m
MIN_CONNECTED = 0.5  # share of the walkable tiles the largest graph component must hold
REGENERATE_TRIES = 10

NAMES = ("floor0", "floor1", "wall", "obstacle", "stairs_px", "stairs_nx", "stairs_py",
         "stairs_ny")
CHARS = ".:#o><^v"  # one per name; maps are drawn with +x to the right and +y up
FLOOR0, FLOOR1, WALL, OBSTACLE = 0, 1, 2, 3
STAIRS_AXIS = {4: (1, 0), 5: (-1, 0), 6: (0, 1), 7: (0, -1)}  # the direction the stairs rise
WALKABLE_LEVEL = {FLOOR0: 0, FLOOR1: 1}  # floor tiles and their level (stairs join both)

# Hand-drawn examples. Corridors, rooms with doors, detours around walls, narrow passages past
# obstacles; platforms (':') reached by stairs whose foot is ground, whose top is platform and
# whose sides are wall or more of the same stairs (a wide flight); platforms meet the ground
# nowhere else (no drops: with them, generated platforms were mostly islands no stairs reached,
# 3 % of floor1 tiles reachable against 54 % without). The maps are drawn with walls sparse
# and flights wide because the collapse under-produces constrained tiles: stairs are 5.8 % of
# these maps and about 1.5 % of generated tiles.
EXAMPLES = (
    """
    ......#.....
    ..o...#..o..
    ......#.....
    ............
    ......#.....
    ###.###.####
    ........o...
    .####.####..
    .#........#.
    .#..o.....#.
    .#........#.
    ............
    """,
    """
    ............
    ..o......o..
    ............
    ##vvvvvvvv##
    ::::::::::::
    ::::::#:::::
    ::::::::::::
    #^^^^###^^^^
    ............
    ....o.......
    ............
    ............
    """,
    """
    ............
    ...#vvvv#...
    ...>::::<...
    ...>::::<...
    ...>::::<...
    ...#^^^^#...
    ............
    .o......o...
    ............
    .....##.....
    .....##...o.
    ............
    """,
    """
    ..#.....#....
    ..#..o..#....
    ..#.....#.o..
    ..###.###....
    .............
    ##.######v###
    ...#:::::::#.
    .o.#:#####:#.
    ...#:#...#:<.
    ...>:#.o.#:#.
    ...#:#...#:#.
    ...#^#...#^#.
    .............
    """,
    """
    ::::::::::::
    ::::::::::::
    ::##^^####::
    ::#......#::
    ::#..o...>::
    ::#......#::
    ::########::
    ::::::::::::
    :::##:::::::
    :::##:::##::
    ::::::::##::
    ::::::::::::
    """,
    """
    ::::::::::::
    ::::::::::::
    ##^^^^##^^##
    ............
    ....o.......
    ##vv####vv##
    ::::::::::::
    ::::::::::::
    ####^^^^####
    ............
    .o.....o....
    ............
    """,
    """
    ::::::<.....
    ::::::<..o..
    ::::::<.....
    ::::::#.....
    ::::::<.....
    ::::::<.....
    #^^^^##.....
    .........o..
    ..o.........
    ....#vvvvvvv
    ....>:::::::
    ....>:::::::
    """,
)


def from_text(text: str) -> np.ndarray:
    """(n, m) tile indices of a drawn map (rows top to bottom are +y to -y)."""
    rows = [r.strip() for r in text.strip("\n").splitlines() if r.strip()]
    return np.array([[CHARS.index(c) for c in row] for row in rows[::-1]]).T


def to_text(tiles: np.ndarray) -> str:
    """The drawing of a tile grid (inverse of from_text)."""
    return "\n".join("".join(CHARS[t] for t in tiles[:, j]) for j in
                     range(tiles.shape[1] - 1, -1, -1))


def _symmetries(tiles: np.ndarray) -> list[np.ndarray]:
    """The 8 rotations and mirror images of a map, stairs turned with it."""
    out = []
    for rot in range(4):
        for mirror in (False, True):
            r = np.linalg.matrix_power(np.array([[0, -1], [1, 0]]), rot)  # quarter turns
            if mirror:
                r = np.array([[-1, 0], [0, 1]]) @ r
            n, m = tiles.shape
            ij = np.stack(np.meshgrid(np.arange(n), np.arange(m), indexing="ij"), -1)
            moved = ij @ r.T
            moved -= moved.reshape(-1, 2).min(axis=0)
            grid = np.zeros(tuple(moved.reshape(-1, 2).max(axis=0) + 1), int)
            turned = tiles.copy()
            for t, axis in STAIRS_AXIS.items():
                new_axis = tuple(int(v) for v in r @ axis)
                turned[tiles == t] = next(k for k, a in STAIRS_AXIS.items() if a == new_axis)
            grid[moved[..., 0], moved[..., 1]] = turned
            out.append(grid)
    return out


def example_tiles() -> list[np.ndarray]:
    return [s for text in EXAMPLES for s in _symmetries(from_text(text))]


RULES: TileRules = learn_rules(example_tiles(), NAMES)


@dataclass
class GraphPath:
    nodes: list[int]
    points: np.ndarray  # (k, 2) node positions, start to goal
    length: float  # m, graph shortest distance


@dataclass
class GeneratedWorld:
    seed: int
    tiles: np.ndarray  # (n, n) tile indices into names
    names: tuple[str, ...]
    heights: np.ndarray  # (nx, ny) m, sample [i, j] at origin + (i + 0.5, j + 0.5) * resolution
    origin: np.ndarray  # (2,)
    graph: nx.Graph  # node i * n + j for tile (i, j): pos (x, y), z, tile (i, j); edge length
    boxes: list[tuple[float, float, float, float, float]]  # (x0, x1, y0, y1, top)

    @classmethod
    def generate(cls, seed: int, size: int = 10) -> "GeneratedWorld":
        """A size x size tile world, the same for the same seed. Collapses again (same random
        stream) while the largest graph component holds under MIN_CONNECTED of the walkable
        tiles, so few worlds are a scatter of unconnected rooms."""
        rng = np.random.default_rng(seed)
        for _ in range(REGENERATE_TRIES):
            world = cls.from_tiles(collapse(RULES, (size, size), rng, boundary=WALL), seed, rng)
            largest = max((len(c) for c in nx.connected_components(world.graph)), default=0)
            if largest >= MIN_CONNECTED * world.graph.number_of_nodes():
                break
        return world

    @classmethod
    def from_tiles(cls, tiles: np.ndarray, seed: int = 0,
                   rng: np.random.Generator | None = None) -> "GeneratedWorld":
        """The world of a given (n, n) tile grid (a drawn map: from_text); rng places the
        obstacle boxes (default: seeded by seed)."""
        tiles = np.asarray(tiles, int)
        if tiles.ndim != 2 or tiles.shape[0] != tiles.shape[1]:
            raise ValueError(f"tiles must be a square grid, not {tiles.shape}")
        rng = np.random.default_rng(seed) if rng is None else rng
        boxes = _boxes(tiles, rng)
        heights, origin = _rasterize(boxes, tiles.shape[0])
        world = cls(seed=seed, tiles=tiles, names=NAMES, heights=heights, origin=origin,
                    graph=nx.Graph(), boxes=boxes)
        world.graph = _graph(world)
        return world

    # --- lookups -------------------------------------------------------------------------
    def height(self, xy: np.ndarray) -> np.ndarray:
        """Bilinear static ground height (m) at (..., 2) map points; outside the grid the
        nearest sample (the border wall)."""
        return bilinear(self.heights, self.origin, HEIGHT_RESOLUTION, xy)

    def tile_at(self, xy: np.ndarray) -> np.ndarray:
        """(...,) tile index under (..., 2) map points, -1 outside the tile grid."""
        cell = np.floor(np.asarray(xy, float) / TILE_SIZE).astype(int)
        n = self.tiles.shape[0]
        inside = np.all((cell >= 0) & (cell < n), axis=-1)
        c = np.clip(cell, 0, n - 1)
        return np.where(inside, self.tiles[c[..., 0], c[..., 1]], -1)

    def node_xy(self, nodes: list[int] | np.ndarray) -> np.ndarray:
        """(k, 2) positions of graph nodes."""
        return np.array([self.graph.nodes[v]["pos"] for v in nodes], float).reshape(-1, 2)

    def node_at(self, xy: np.ndarray) -> int | None:
        """The node of the tile under a map point, None where that tile is not walkable."""
        i, j = np.floor(np.asarray(xy, float) / TILE_SIZE).astype(int)
        node = int(i) * self.tiles.shape[0] + int(j)
        return node if node in self.graph and 0 <= i < self.tiles.shape[0] else None

    def spawn_pose(self, path: GraphPath, rng: np.random.Generator) -> np.ndarray:
        """(x, y, yaw) at the path's start, heading uniform in [-pi, pi)."""
        x, y = path.points[0]
        return np.array([x, y, rng.uniform(-np.pi, np.pi)])

    def sample_path(self, rng: np.random.Generator, min_length: float, max_length: float,
                    tries: int = 20) -> GraphPath | None:
        """A shortest path between two nodes of one component whose graph distance lies in
        [min_length, max_length]; None when `tries` random starts found none."""
        nodes = sorted(self.graph.nodes)
        if not nodes:
            return None
        for _ in range(tries):
            start = nodes[rng.integers(len(nodes))]
            dist, paths = nx.single_source_dijkstra(self.graph, start, cutoff=max_length,
                                                    weight="length")
            goals = sorted(v for v, d in dist.items() if min_length <= d <= max_length)
            if goals:
                goal = goals[rng.integers(len(goals))]
                return GraphPath(nodes=paths[goal], points=self.node_xy(paths[goal]),
                                 length=float(dist[goal]))
        return None

    def to_text(self) -> str:
        return to_text(self.tiles)

    # --- MuJoCo --------------------------------------------------------------------------
    def add_to_spec(self, spec: mujoco.MjSpec) -> None:
        """Ground plane (the first world geom) and the static boxes."""
        # priority 1 as policies/llc/training/terrain.py: the ground's friction is the
        # contact's, so friction randomization on world geoms reaches the wheels
        size = self.heights.shape[0] * HEIGHT_RESOLUTION
        spec.worldbody.add_geom(name="terrain_ground", type=mujoco.mjtGeom.mjGEOM_PLANE,
                                size=[size, size, 1.0], friction=list(FRICTION), priority=1,
                                group=rc.GROUP_WORLD,
                                pos=[self.origin[0] + size / 2, self.origin[1] + size / 2, 0])
        for k, (x0, x1, y0, y1, top) in enumerate(self.boxes):
            spec.worldbody.add_geom(
                name=f"world_box_{k}", type=mujoco.mjtGeom.mjGEOM_BOX, group=rc.GROUP_WORLD,
                friction=list(FRICTION), priority=1, rgba=_box_colour(top),
                size=[(x1 - x0) / 2, (y1 - y0) / 2, (top + GROUND_DEPTH) / 2],
                pos=[(x0 + x1) / 2, (y0 + y1) / 2, (top - GROUND_DEPTH) / 2])


def _box_colour(top: float) -> list[float]:
    if top > LEVEL_HEIGHT + 1e-6:
        return [0.55, 0.55, 0.6, 1.0]  # walls and obstacles
    return [0.75, 0.7, 0.55, 1.0]  # platforms and stairs


def _runs(mask: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Rectangles (i0, i1, j0, j1), end exclusive, that cover a boolean tile mask: runs along
    i, merged along j while the run repeats (fewer geoms than one box per tile)."""
    n, m = mask.shape
    open_runs: dict[tuple[int, int], int] = {}  # (i0, i1) -> j0
    rects = []
    for j in range(m + 1):
        runs = set()
        if j < m:
            i = 0
            while i < n:
                if mask[i, j]:
                    i0 = i
                    while i < n and mask[i, j]:
                        i += 1
                    runs.add((i0, i))
                i += 1
        for run in list(open_runs):
            if run not in runs:
                rects.append((*run, open_runs.pop(run), j))
        for run in runs:
            open_runs.setdefault(run, j)
    return sorted(rects)


def _boxes(tiles: np.ndarray, rng: np.random.Generator) -> list[tuple]:
    """Static boxes (x0, x1, y0, y1, top) of a tile grid and its border wall."""
    t, n = TILE_SIZE, tiles.shape[0]
    boxes = []
    for kind, top in ((WALL, WALL_HEIGHT), (FLOOR1, LEVEL_HEIGHT)):
        for i0, i1, j0, j1 in _runs(tiles == kind):
            boxes.append((i0 * t, i1 * t, j0 * t, j1 * t, top))
    for i, j in zip(*np.nonzero(tiles >= min(STAIRS_AXIS)), strict=True):
        (ax, ay), x0, y0 = STAIRS_AXIS[int(tiles[i, j])], i * t, j * t
        for k in range(1, RISERS + 1):  # tread k (top k risers up) spans [(k-1), k] treads
            a, b = (k - 1) * TREAD, k * TREAD
            if ax:  # rising toward +x takes the treads from the -x edge, toward -x from +x
                xa, xb = (x0 + a, x0 + b) if ax > 0 else (x0 + t - b, x0 + t - a)
                boxes.append((xa, xb, y0, y0 + t, k * RISER))
            else:
                ya, yb = (y0 + a, y0 + b) if ay > 0 else (y0 + t - b, y0 + t - a)
                boxes.append((x0, x0 + t, ya, yb, k * RISER))
    for i, j in zip(*np.nonzero(tiles == OBSTACLE), strict=True):
        w = rng.uniform(*OBSTACLE_WIDTH, 2)
        c = np.array([i, j]) * t + w / 2 + rng.uniform(0, 1, 2) * (t - w)
        boxes.append((c[0] - w[0] / 2, c[0] + w[0] / 2, c[1] - w[1] / 2, c[1] + w[1] / 2,
                      float(rng.uniform(*OBSTACLE_HEIGHT))))
    e, b = n * t, BORDER
    boxes += [(-b, e + b, -b, 0.0, WALL_HEIGHT), (-b, e + b, e, e + b, WALL_HEIGHT),
              (-b, 0.0, 0.0, e, WALL_HEIGHT), (e, e + b, 0.0, e, WALL_HEIGHT)]
    return [tuple(float(v) for v in box) for box in boxes]


def _rasterize(boxes: list[tuple], size: int) -> tuple[np.ndarray, np.ndarray]:
    """Height grid over the tiles and the border: the top of the highest box over each sample
    centre, 0 (the plane) elsewhere."""
    r = HEIGHT_RESOLUTION
    origin = np.array([-BORDER, -BORDER])
    count = round((size * TILE_SIZE + 2 * BORDER) / r)
    heights = np.zeros((count, count))
    for x0, x1, y0, y1, top in boxes:
        # samples whose centre origin + (i + 0.5) r lies in [x0, x1)
        i0, i1 = (np.ceil((np.array([x0, x1]) - origin[0]) / r - 0.5 - 1e-9)).astype(int)
        j0, j1 = (np.ceil((np.array([y0, y1]) - origin[1]) / r - 0.5 - 1e-9)).astype(int)
        block = heights[max(i0, 0):i1, max(j0, 0):j1]
        np.maximum(block, top, out=block)
    return heights, origin


def _graph(world: GeneratedWorld) -> nx.Graph:
    """Nodes on walkable tile centres; candidate edges between same-level floor neighbours
    (8-neighbour, a diagonal only past two same-level floor tiles) and along each stair's
    axis; a candidate stays only where the height grid shows it drivable."""
    tiles, n = world.tiles, world.tiles.shape[0]
    g = nx.Graph()
    level = WALKABLE_LEVEL
    for i, j in zip(*np.nonzero(np.isin(tiles, [FLOOR0, FLOOR1, *STAIRS_AXIS])), strict=True):
        pos = ((i + 0.5) * TILE_SIZE, (j + 0.5) * TILE_SIZE)
        g.add_node(int(i * n + j), pos=pos, z=float(world.height(np.array(pos))),
                   tile=(int(i), int(j)))

    def at(i: int, j: int) -> int:
        return int(tiles[i, j]) if 0 <= i < n and 0 <= j < n else WALL

    candidates = []
    for i in range(n):
        for j in range(n):
            a = at(i, j)
            if a in level:
                for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
                    b = at(i + di, j + dj)
                    if level.get(b, -1) != level[a]:
                        continue
                    diagonal = di and dj
                    if diagonal and not (level.get(at(i + di, j), -1) == level[a]
                                         == level.get(at(i, j + dj), -1)):
                        continue
                    candidates.append(((i, j), (i + di, j + dj)))
            elif a in STAIRS_AXIS:
                ax, ay = STAIRS_AXIS[a]
                if at(i - ax, j - ay) == FLOOR0:  # foot
                    candidates.append(((i - ax, j - ay), (i, j)))
                if at(i + ax, j + ay) == FLOOR1:  # top
                    candidates.append(((i, j), (i + ax, j + ay)))
    if not candidates:
        return g
    ends = np.array([[g.nodes[p * n + q]["pos"] for p, q in pair] for pair in candidates])
    ok = edges_drivable(world, ends[:, 0], ends[:, 1])
    for ((p, q), (r, s)), a, b, keep in zip(candidates, ends[:, 0], ends[:, 1], ok,
                                            strict=True):
        if keep:
            g.add_edge(p * n + q, r * n + s, length=float(np.linalg.norm(b - a)))
    return g


def edges_drivable(world: GeneratedWorld, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(e,) bool: the straight lines a -> b ((e, 2) each) have no height jump above
    MAX_EDGE_STEP between samples <= EDGE_SAMPLE apart, and everything within EDGE_CLEARANCE
    to either side stands at the line's height (no wall, obstacle or level drop beside it)."""
    length = np.linalg.norm(b - a, axis=-1)
    count = int(np.ceil(length.max() / EDGE_SAMPLE)) + 1
    s = np.linspace(0, 1, count)
    line = a[:, None] + s[None, :, None] * (b - a)[:, None]  # (e, count, 2)
    h = world.height(line)
    smooth = np.abs(np.diff(h, axis=1)).max(axis=1) <= MAX_EDGE_STEP
    normal = np.stack([-(b - a)[:, 1], (b - a)[:, 0]], -1) / length[:, None]
    offsets = np.arange(-EDGE_CLEARANCE, EDGE_CLEARANCE + 1e-9, EDGE_SAMPLE)
    side = line[:, :, None] + offsets[None, None, :, None] * normal[:, None, None]
    level = np.abs(world.height(side) - h[..., None]).max(axis=(1, 2)) <= CLEARANCE_TOLERANCE
    return smooth & level
