"""Small synthetic scenes for the perception tests: boxes, a scanner that casts real rays.

A scene is a list of boxes (centre, half sizes). `prescan_of` samples their faces on a grid
(the reference cloud), `Scanner` casts the simulator's rotating LiDAR against the same boxes
from a given pose (a static sweep, so no motion distortion).
"""

import mujoco
import numpy as np

from sim.robot import constants as rc
from sim.sensors import VLP16, LidarSpec, cast_full_scan

Box = tuple[tuple[float, float, float], tuple[float, float, float]]

GROUND: Box = ((0.0, 0.0, -0.05), (30.0, 30.0, 0.05))


def open_scene() -> list[Box]:
    """A square with irregular buildings, poles and a kiosk: well constrained everywhere."""
    return [GROUND,
            ((12.0, 2.0, 3.0), (1.0, 6.0, 3.0)), ((-9.0, -4.0, 2.5), (1.5, 4.0, 2.5)),
            ((2.0, 11.0, 2.0), (5.0, 1.0, 2.0)), ((-3.0, -10.0, 4.0), (3.0, 1.2, 4.0)),
            ((5.0, -4.0, 0.6), (0.6, 0.4, 0.6)), ((-4.0, 4.0, 1.0), (0.2, 0.2, 1.0)),
            ((7.0, 6.0, 1.5), (1.2, 0.8, 1.5)), ((-7.0, 8.0, 0.5), (0.5, 1.5, 0.5)),
            ((0.5, -6.5, 0.3), (1.0, 0.3, 0.3)), ((9.0, -9.0, 1.5), (1.0, 1.0, 1.5))]


def corridor_scene(width: float = 2.0, length: float = 60.0) -> list[Box]:
    """A covered passage along x: walls at +-width/2, a roof, open ends far away."""
    half = width / 2
    return [GROUND,
            ((0.0, half + 0.1, 1.5), (length / 2, 0.1, 1.5)),
            ((0.0, -half - 0.1, 1.5), (length / 2, 0.1, 1.5)),
            ((0.0, 0.0, 3.1), (length / 2, half + 0.2, 0.1))]


def box_mjcf(boxes: list[Box], sites: dict[str, tuple] | None = None) -> str:
    """MJCF with the boxes in the world and a mocap 'rig' body carrying sensor sites."""
    geoms = "\n".join(f'<geom type="box" pos="{c[0]} {c[1]} {c[2]}" size="{h[0]} {h[1]} {h[2]}"'
                      f' group="{rc.GROUP_WORLD}"/>' for c, h in boxes)
    sites = sites or {"lidar": ((0, 0, 0), (0, 0, 0))}
    site_xml = "\n".join(f'<site name="{n}" pos="{p[0]} {p[1]} {p[2]}" '
                         f'euler="{e[0]} {e[1]} {e[2]}"/>' for n, (p, e) in sites.items())
    return (f'<mujoco><compiler angle="radian"/><worldbody>{geoms}'
            f'<body name="rig" mocap="true">{site_xml}</body></worldbody></mujoco>')


def prescan_of(boxes: list[Box], spacing: float = 0.05, seed: int = 0,
               extent: float = 25.0) -> np.ndarray:
    """Points on every box face on a `spacing` grid (ground limited to +-extent), jittered."""
    rng = np.random.default_rng(seed)
    out = []
    for (cx, cy, cz), (hx, hy, hz) in boxes:
        c, h = np.array([cx, cy, cz]), np.array([hx, hy, hz])
        h = np.minimum(h, extent)
        for axis in range(3):
            u, v = [a for a in range(3) if a != axis]
            gu = np.arange(-h[u], h[u] + 1e-9, spacing)
            gv = np.arange(-h[v], h[v] + 1e-9, spacing)
            mu, mv = np.meshgrid(gu, gv, indexing="ij")
            for sign in (-1.0, 1.0):
                if axis == 2 and sign < 0 and cz - hz <= 0.0:
                    continue  # the underside of what stands on the ground is never seen
                face = np.zeros((mu.size, 3))
                face[:, u], face[:, v] = mu.ravel(), mv.ravel()
                face[:, axis] = sign * h[axis]
                out.append(face + c)
    points = np.concatenate(out)
    return points + rng.normal(0.0, 0.005, points.shape)


class Scanner:
    """Casts a LiDAR sweep from a pose in a box scene (the rig carries the sensor sites)."""

    def __init__(self, boxes: list[Box], spec: LidarSpec | None = None,
                 sites: dict[str, tuple] | None = None, seed: int = 0):
        self.model = mujoco.MjModel.from_xml_string(box_mjcf(boxes, sites))
        self.data = mujoco.MjData(self.model)
        self.spec = spec or LidarSpec(**{**VLP16.__dict__, "site": "lidar"})
        self.rng = np.random.default_rng(seed)

    def place(self, pose: np.ndarray) -> None:
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, pose[:3, :3].ravel())
        self.data.mocap_pos[0], self.data.mocap_quat[0] = pose[:3, 3], quat
        mujoco.mj_forward(self.model, self.data)

    def scan(self, pose: np.ndarray, spec: LidarSpec | None = None):
        self.place(pose)
        return cast_full_scan(spec or self.spec, self.model, self.data, self.rng)
