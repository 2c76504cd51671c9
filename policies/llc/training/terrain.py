"""Parameterized training terrains on one heightfield (a grid of 8 m tiles).

Columns are terrain types, rows are difficulty levels 0..LEVELS-1; each tile is one terrain
parameter setting, which the Minimal-Criterion filter (curriculum.py) keeps or discards.
Types (difficulty parameter at level 0 -> level LEVELS-1), named after what a robot that
leaves the tile centre meets:
  flat; bumpy (amplitude 1 -> 14 cm, up to the wheel radius); slope_down / slope_up
  (a pyramid to drive down, a ridge to climb out of a valley, 2 -> 25 deg); step_up /
  step_down (a 3 m pit or platform, 5 -> 40 cm); stairs_up / stairs_down (0.3 m treads,
  5 -> 20 cm risers).
Every tile meets its neighbours within one of its own steps: the climbing tiles come back
down to the ground before their edge (otherwise the valley's rim and the top of the stairs
up would stand 0.4-1.6 m over the next tile, and robots that drive on fall off them).
Heights are looked up in numpy (bilinear), so height scans need no ray casting. In MuJoCo,
flat ground is a plane, steps and stairs are boxes, and only the bumpy and sloped columns are
heightfields (hfield collisions cost ~3x more than boxes and planes); all heights are >= 0.
"""

from dataclasses import dataclass

import mujoco
import numpy as np

from sim.height_grid import bilinear

# the column order is what saved curricula index
TYPES = ("flat", "bumpy", "slope_down", "slope_up", "step_up", "step_down", "stairs_up",
         "stairs_down")
LEVELS = 10
TILE = 8.0  # m
BORDER = 8.0  # flat margin around the grid, m
RESOLUTION = 0.1  # m per heightfield sample
HFIELD_TYPES = ("bumpy", "slope_down", "slope_up")
STAIRS_TYPES = ("stairs_up", "stairs_down")  # curriculum.stairs_share
# ground where a lifted wheel is never needed (reward/unprompted_stepping, wheel_split):
# bumps throw the wheels up, and on steep descents a leg lifted to brace may be the safe
# gait (with the slopes counted, a teacher-student pair lost the 20 deg descent)
ROLLABLE_TYPES = ("flat",)
STEP_HALF = 1.5  # m, half size of the pit / platform of the step tiles
TREAD = 0.3  # m
STAIRS = 8  # risers of the stairs down, from the top landing to the ground
RIDGE_RUN = 1.3  # m of slope up to the ridge of slope_up, and as much back down to its edge
STAIRS_UP = 5  # risers up to the top tread of stairs_up; then down as many to its edge


def level_parameter(kind: str, level: int) -> float:
    """The difficulty parameter of a tile (m or deg)."""
    a = level / (LEVELS - 1)
    return {"flat": 0.0, "bumpy": 0.01 + 0.13 * a, "slope_up": 2 + 23 * a,
            "slope_down": 2 + 23 * a, "step_up": 0.05 + 0.35 * a, "step_down": 0.05 + 0.35 * a,
            "stairs_up": 0.05 + 0.15 * a, "stairs_down": 0.05 + 0.15 * a}[kind]


def _tile(kind: str, level: int, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, n) heights of one tile; the robot spawns at its centre."""
    p = level_parameter(kind, level)
    c = (np.arange(n) + 0.5) * RESOLUTION - TILE / 2
    x, y = np.meshgrid(c, c, indexing="ij")
    cheb = np.maximum(np.abs(x), np.abs(y))  # distance from the centre, square rings
    if kind == "flat":
        return np.zeros((n, n))
    if kind == "bumpy":
        coarse = rng.uniform(-1, 1, (n // 8 + 2, n // 8 + 2))
        bumps = np.kron(coarse, np.ones((8, 8)))[:n, :n]  # 40 cm cells
        return p * (bumps + 1) / 2
    grade = np.tan(np.radians(p))
    if kind == "slope_down":  # a pyramid: the robot starts on its peak, 3 m of slope all around
        return grade * np.clip(TILE / 2 - 1.0 - cheb, 0, None)
    if kind == "slope_up":  # a valley: flat 2 m floor, climbs to a 0.4 m wide ridge, down
        return grade * np.clip(np.minimum(np.minimum(cheb - 1.0, TILE / 2 - cheb), RIDGE_RUN),
                               0, None)
    inside = cheb < STEP_HALF
    if kind == "step_up":  # start in a 3 m pit, step up out of it
        return np.where(inside, 0.0, p)
    if kind == "step_down":  # start on a 3 m platform, step down from it
        return np.where(inside, p, 0.0)
    if kind == "stairs_up":  # a 2 m landing, risers up to the top tread, down to the edge
        up = np.floor((cheb - 1.0) / TREAD) + 1
        down = np.floor((TILE / 2 - cheb) / TREAD)
        return p * np.clip(np.minimum(up, down), 0, STAIRS_UP)
    if kind == "stairs_down":  # a 2 m top landing, STAIRS risers down to the edge
        steps = np.minimum(np.floor(np.clip(cheb - 1.0, 0, None) / TREAD) + 1, STAIRS)
        return p * (STAIRS - np.where(cheb < 1.0, 0, steps))
    raise ValueError(kind)


def _tile_boxes(kind: str, level: int) -> list[tuple[float, float, float, float, float]]:
    """Boxes (x0, x1, y0, y1, top) relative to the tile centre that build a box-type tile."""
    p, h = level_parameter(kind, level), TILE / 2

    def frame(inner: float, top: float, outer: float = h) -> list:  # inner <= cheb <= outer
        return [(-outer, outer, inner, outer, top), (-outer, outer, -outer, -inner, top),
                (inner, outer, -inner, inner, top), (-outer, -inner, -inner, inner, top)]

    if kind == "step_up":
        return frame(STEP_HALF, p)
    if kind == "step_down":
        return [(-STEP_HALF, STEP_HALF, -STEP_HALF, STEP_HALF, p)]
    if kind == "stairs_up":  # riser k stands where k risers are climbed and k are still to go
        return [b for k in range(1, STAIRS_UP + 1)
                for b in frame(1.0 + (k - 1) * TREAD, k * p, h - k * TREAD)]
    if kind == "stairs_down":
        half = [1.0 + (STAIRS - k) * TREAD if k < STAIRS else 1.0 for k in range(1, STAIRS + 1)]
        return [(-a, a, -a, a, k * p) for k, a in zip(range(1, STAIRS + 1), half, strict=True)]
    return []


@dataclass
class Terrain:
    heights: np.ndarray  # (nx, ny) metres
    origin: np.ndarray  # (2,) map position of sample [0, 0]

    @classmethod
    def generate(cls, seed: int = 0) -> "Terrain":
        rng = np.random.default_rng(seed)
        n = round(TILE / RESOLUTION)
        border = round(BORDER / RESOLUTION)
        nx, ny = len(TYPES) * n + 2 * border, LEVELS * n + 2 * border
        heights = np.zeros((nx, ny))
        for ti, kind in enumerate(TYPES):
            for level in range(LEVELS):
                i0, j0 = border + ti * n, border + level * n
                heights[i0:i0 + n, j0:j0 + n] = _tile(kind, level, n, rng)
        return cls(heights=heights, origin=np.array([-BORDER, -BORDER]))

    def tile_center(self, type_index: np.ndarray, level: np.ndarray) -> np.ndarray:
        """(k, 2) map positions of tile centres."""
        return np.stack([(np.asarray(type_index) + 0.5) * TILE,
                         (np.asarray(level) + 0.5) * TILE], axis=-1)

    def type_at(self, xy: np.ndarray) -> np.ndarray:
        """(...,) column (index into TYPES) of the tile under (..., 2) map points; -1 on the
        border."""
        cell = np.floor(np.asarray(xy) / TILE).astype(int)
        column, row = cell[..., 0], cell[..., 1]
        inside = (column >= 0) & (column < len(TYPES)) & (row >= 0) & (row < LEVELS)
        return np.where(inside, column, -1)

    def height(self, xy: np.ndarray) -> np.ndarray:
        """Bilinear terrain height at (..., 2) map points."""
        return bilinear(self.heights, self.origin, RESOLUTION, xy)

    def normal(self, xy: np.ndarray) -> np.ndarray:
        """(..., 3) unit terrain normals from central differences over 10 cm."""
        d = 2 * RESOLUTION
        dx = np.array([d / 2, 0.0])
        dy = np.array([0.0, d / 2])
        gx = (self.height(xy + dx) - self.height(xy - dx)) / d
        gy = (self.height(xy + dy) - self.height(xy - dy)) / d
        n = np.stack([-gx, -gy, np.ones_like(gx)], axis=-1)
        return n / np.linalg.norm(n, axis=-1, keepdims=True)

    def add_to_spec(self, spec: mujoco.MjSpec) -> None:
        """Ground plane, one heightfield per hfield column, boxes for steps and stairs."""
        # priority 1, as in the twin (sim/sites/builder.py): the terrain's friction is the
        # contact's. Without it MuJoCo takes the max of both geoms, so the wheels' 0.9 overrode
        # the friction randomization below it (training saw 0.9-1.1, never 0.4-0.9).
        friction = [0.8, 0.02, 0.002]
        size = self.heights.shape[0] * RESOLUTION
        spec.worldbody.add_geom(name="terrain_ground", type=mujoco.mjtGeom.mjGEOM_PLANE,
                                size=[size, size, 1.0], friction=friction, priority=1,
                                pos=[self.origin[0] + size / 2, self.origin[1] + size / 2, 0])
        n, border = round(TILE / RESOLUTION), round(BORDER / RESOLUTION)
        for ti, kind in enumerate(TYPES):
            x_center = (ti + 0.5) * TILE
            if kind in HFIELD_TYPES:
                column = self.heights[border + ti * n:border + (ti + 1) * n,
                                      border:border + LEVELS * n]
                top = max(float(column.max()), 1e-3)
                spec.add_hfield(name=f"terrain_{kind}", nrow=column.shape[1],
                                ncol=column.shape[0], size=[TILE / 2, LEVELS * TILE / 2, top,
                                                            0.1],
                                userdata=(column.T / top).ravel().tolist())
                spec.worldbody.add_geom(name=f"terrain_{kind}",
                                        type=mujoco.mjtGeom.mjGEOM_HFIELD,
                                        hfieldname=f"terrain_{kind}", friction=friction, priority=1,
                                        pos=[x_center, LEVELS * TILE / 2, 0.0])
                continue
            for level in range(LEVELS):
                y_center = (level + 0.5) * TILE
                for x0, x1, y0, y1, top in _tile_boxes(kind, level):
                    spec.worldbody.add_geom(
                        type=mujoco.mjtGeom.mjGEOM_BOX, friction=friction, priority=1,
                        size=[(x1 - x0) / 2, (y1 - y0) / 2, (top + 0.1) / 2],
                        pos=[x_center + (x0 + x1) / 2, y_center + (y0 + y1) / 2,
                             (top - 0.1) / 2])
