"""Dynamic obstacles: boxes that drive toward their robot, for n independent robots at once.

Each robot has its own k box slots (a random number of them active per episode), placed on
open ground 3-8 m away from it, so none starts within the robot's 1.5 m surroundings. Boxes
move straight toward their robot at their own speed and stop where their footprint would
leave open ground (then slide along the wall, x or y alone), and on reaching it.
In MuJoCo they are mocap bodies that only the robot collides with; the height the HLC sees
is max(world.height, tops).
"""

from dataclasses import dataclass, field

import mujoco
import numpy as np
from scipy.ndimage import distance_transform_cdt

from sim.robot import constants as rc
from sim.wfc_world import FLOOR0, HEIGHT_RESOLUTION, GeneratedWorld

SPEED = (0.1, 0.5)  # m/s
SIZE = (0.4, 0.8)  # m, side of the square footprint
HEIGHT = (0.5, 1.0)  # m
DISTANCE = (3.0, 8.0)  # m from the robot at spawn
MAX_BOXES = 8  # slots in a MuJoCo model (add_moving_boxes default)
MOVING_BOX_NAMES = tuple(f"moving_box_{i}" for i in range(MAX_BOXES))
PARKING_Z = -50.0  # m, where inactive boxes wait, out of every sensor's reach
GEOM_HALF_HEIGHT = HEIGHT[1] / 2  # the geom is the tallest box, sunk to show its height
OPEN_GROUND = 0.01  # m: height grid samples at most this high count as open ground
PLACE_TRIES = 64


@dataclass
class MovingBoxes:
    centers: np.ndarray  # (n, k, 2) m, map frame
    half_size: np.ndarray  # (n, k) m, half the side of the square footprint
    height: np.ndarray  # (n, k) m, top above the ground
    speed: np.ndarray  # (n, k) m/s
    active: np.ndarray  # (n, k) bool
    # on the world's height grid (None: boxes move freely): the largest half side of a
    # square footprint centred in each sample that stays on open ground
    clearance: np.ndarray | None = field(default=None, repr=False)
    origin: np.ndarray | None = None  # (2,) map position of clearance[0, 0]'s corner
    resolution: float = HEIGHT_RESOLUTION

    @classmethod
    def empty(cls, n: int, k: int) -> "MovingBoxes":
        z = np.zeros((n, k))
        return cls(centers=np.zeros((n, k, 2)), half_size=z.copy(), height=z.copy(),
                   speed=z.copy(), active=np.zeros((n, k), bool))

    @classmethod
    def sample(cls, rng: np.random.Generator, world: GeneratedWorld, robot_xy: np.ndarray,
               max_boxes: int) -> "MovingBoxes":
        """0..max_boxes boxes per robot on open floor0 ground 3-8 m from it."""
        robot_xy = np.asarray(robot_xy, float).reshape(-1, 2)
        n = len(robot_xy)
        boxes = cls.empty(n, max_boxes)
        boxes.clearance = open_ground_clearance(world.heights)
        boxes.origin = np.asarray(world.origin, float)
        count = rng.integers(0, max_boxes + 1, n)
        for r in range(n):
            for slot in range(count[r]):
                half = rng.uniform(*SIZE) / 2
                for _ in range(PLACE_TRIES):
                    d, a = rng.uniform(*DISTANCE), rng.uniform(-np.pi, np.pi)
                    c = robot_xy[r] + d * np.array([np.cos(a), np.sin(a)])
                    if world.tile_at(c) == FLOOR0 and boxes._fits(c[None], np.array([half]))[0]:
                        boxes.centers[r, slot] = c
                        boxes.half_size[r, slot] = half
                        boxes.height[r, slot] = rng.uniform(*HEIGHT)
                        boxes.speed[r, slot] = rng.uniform(*SPEED)
                        boxes.active[r, slot] = True
                        break
        return boxes

    def _fits(self, centers: np.ndarray, half: np.ndarray) -> np.ndarray:
        """(m,) bool: the square footprints (centres (m, 2), half sides (m,)) stand on open
        ground."""
        if self.clearance is None:
            return np.ones(len(centers), bool)
        cell = np.floor((centers - self.origin) / self.resolution).astype(int)
        nx_, ny_ = self.clearance.shape
        inside = ((cell >= 0) & (cell < [nx_, ny_])).all(axis=-1)
        c = np.clip(cell, 0, [nx_ - 1, ny_ - 1])
        return inside & (self.clearance[c[:, 0], c[:, 1]] >= half)

    def advance(self, robot_xy: np.ndarray, dt: float) -> None:
        """Move every active box toward its robot by speed * dt (not past it)."""
        delta = np.asarray(robot_xy, float)[:, None, :] - self.centers  # (n, k, 2)
        dist = np.linalg.norm(delta, axis=-1)
        step = np.minimum(self.speed * dt, dist) * self.active
        move = delta * (step / np.maximum(dist, 1e-9))[..., None]
        if self.clearance is None:
            self.centers += move
            return
        # the full step; else, blocked, the same distance along x or along y alone (sliding
        # along a wall toward the robot); else stay
        flat_d = delta.reshape(-1, 2)
        flat_s = step.ravel()[:, None]
        along_x = np.stack([np.sign(flat_d[:, 0]), np.zeros(len(flat_d))], -1) * np.minimum(
            flat_s, np.abs(flat_d[:, :1]))
        along_y = np.stack([np.zeros(len(flat_d)), np.sign(flat_d[:, 1])], -1) * np.minimum(
            flat_s, np.abs(flat_d[:, 1:]))
        centers = self.centers.reshape(-1, 2).copy()
        half = self.half_size.ravel()
        pending = step.ravel() > 0
        for m in (move.reshape(-1, 2), along_x, along_y):
            ok = pending & self._fits(centers + m, half)
            centers[ok] += m[ok]
            pending &= ~ok
        self.centers = centers.reshape(self.centers.shape)

    def tops(self, xy: np.ndarray) -> np.ndarray:
        """(n, m) the highest active box top over points xy (n, m, 2), 0 where none."""
        d = np.abs(np.asarray(xy, float)[:, :, None, :] - self.centers[:, None])  # (n, m, k, 2)
        inside = (d <= self.half_size[:, None, :, None]).all(axis=-1) & self.active[:, None]
        return np.where(inside, self.height[:, None], 0.0).max(axis=-1, initial=0.0)


def open_ground_clearance(heights: np.ndarray, resolution: float = HEIGHT_RESOLUTION
                          ) -> np.ndarray:
    """Per height grid sample, the half side (m) of the largest square centred anywhere in it
    that covers no sample above OPEN_GROUND: a blocked sample d samples away (chessboard) is
    at least (d - 1/2) samples from any point of this one, and its own half sample nearer."""
    d = distance_transform_cdt(heights <= OPEN_GROUND, metric="chessboard")
    return np.maximum(d - 1, 0) * resolution


def add_moving_boxes(spec: mujoco.MjSpec, k: int = MAX_BOXES) -> None:
    """k mocap box bodies named MOVING_BOX_NAMES[:k], parked below the world. Their geoms
    collide with the robot only (contype 0, conaffinity 2 against the robot's contype 2,
    conaffinity 1), so static boxes and walls do not make contacts with them."""
    if k > len(MOVING_BOX_NAMES):
        raise ValueError(f"at most {len(MOVING_BOX_NAMES)} moving boxes, not {k}")
    for name in MOVING_BOX_NAMES[:k]:
        body = spec.worldbody.add_body(name=name, mocap=True, pos=[0.0, 0.0, PARKING_Z])
        body.add_geom(name=f"{name}_geom", type=mujoco.mjtGeom.mjGEOM_BOX,
                      size=[SIZE[1] / 2, SIZE[1] / 2, GEOM_HALF_HEIGHT], contype=0,
                      conaffinity=2, group=rc.GROUP_WORLD, rgba=[0.85, 0.35, 0.2, 1.0])


def mocap_positions(boxes: MovingBoxes) -> np.ndarray:
    """(n, k, 3) mocap_pos: the geom (GEOM_HALF_HEIGHT half high) sunk so its top is at the
    box's height; inactive boxes parked at PARKING_Z, each slot at its own x."""
    n, k = boxes.active.shape
    pos = np.zeros((n, k, 3))
    pos[..., :2] = boxes.centers
    pos[..., 2] = boxes.height - GEOM_HALF_HEIGHT
    parked = np.stack([np.broadcast_to(np.arange(k) * 2.0, (n, k)), np.zeros((n, k)),
                       np.full((n, k), PARKING_Z)], -1)
    return np.where(boxes.active[..., None], pos, parked)


def geom_sizes(boxes: MovingBoxes) -> np.ndarray:
    """(n, k, 3) geom_size per box (half sides, GEOM_HALF_HEIGHT) for a mujoco.batch.Batch
    that expands geom_size (then geom_rbound = the norm of each row, for the broad phase)."""
    half = np.where(boxes.active, boxes.half_size, SIZE[1] / 2)
    return np.stack([half, half, np.full_like(half, GEOM_HALF_HEIGHT)], -1)
