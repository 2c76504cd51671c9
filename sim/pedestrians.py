"""Pedestrians: kinematic people walking the routes of `site.toml`, and a people detector.

People are mocap bodies (capsules, 0.3 m radius, 1.7 m tall) in geom group 3, so the LiDARs
see them and the robot collides with them, while they ignore physics. The detector plays the
front camera's person detection (the paper's ZED "Spatial Object Detection"): positions of
visible people within the field of view and 20 m, in the base frame, with noise.
"""

from dataclasses import dataclass

import mujoco
import numpy as np

from sim.robot import constants as rc
from sim.site import PedestrianRoute

PERSON_RADIUS = 0.3
PERSON_HEIGHT = 1.7
GIVE_WAY_DISTANCE = 1.5  # m between a person's and the robot's centres
STEP_UP = 1.5  # m: how far above their last footing a person can step onto
_WORLD_ONLY = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)


def person_body_name(index: int) -> str:
    return f"person_{index}"


class Pedestrians:
    """People walking polylines at constant speed (looping, or back and forth)."""

    def __init__(self, routes: tuple[PedestrianRoute, ...]):
        self.routes = routes
        self._paths = [self._polyline(r) for r in routes]
        self._mocap_ids: list[int] = []
        self.waited = np.zeros(len(routes))  # s each person has waited for the robot

    @staticmethod
    def _polyline(route: PedestrianRoute) -> tuple[np.ndarray, np.ndarray]:
        pts = np.array(route.waypoints, dtype=float)
        # a loop closes on its start; an open route is walked there and back
        pts = np.vstack([pts, pts[:1]]) if route.loop else np.vstack([pts, pts[-2::-1]])
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        return pts, np.concatenate([[0.0], np.cumsum(seg)])

    def add_to_spec(self, spec: mujoco.MjSpec) -> None:
        """Add one mocap capsule per person to a world spec."""
        half = PERSON_HEIGHT / 2 - PERSON_RADIUS
        for i, route in enumerate(self.routes):
            x, y = route.waypoints[0]
            body = spec.worldbody.add_body(name=person_body_name(i), mocap=True,
                                           pos=[x, y, PERSON_HEIGHT / 2])
            body.add_geom(name=f"{person_body_name(i)}_geom",
                          type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[PERSON_RADIUS, half, 0],
                          group=rc.GROUP_PEOPLE, rgba=[0.25, 0.45, 0.85, 1.0])

    def bind(self, model: mujoco.MjModel) -> None:
        self._mocap_ids = [int(model.body_mocapid[model.body(person_body_name(i)).id])
                           for i in range(len(self.routes))]

    def positions(self, t: float) -> np.ndarray:
        """(num_people, 2) map-frame positions at time t (each person's walk is delayed by the
        time they have waited for the robot so far)."""
        out = np.zeros((len(self.routes), 2))
        for i, (route, (pts, s)) in enumerate(zip(self.routes, self._paths, strict=True)):
            d = (route.speed * max(t - self.waited[i], 0.0)) % s[-1]
            k = min(int(np.searchsorted(s, d, side="right")) - 1, len(pts) - 2)
            a = (d - s[k]) / max(s[k + 1] - s[k], 1e-9)
            out[i] = pts[k] + a * (pts[k + 1] - pts[k])
        return out

    def give_way(self, robot_xy: np.ndarray, t: float, dt: float) -> None:
        """People about to step closer than `GIVE_WAY_DISTANCE` to the robot wait instead, as
        people on a sidewalk do (they never walk into it)."""
        now, nxt = self.positions(t), self.positions(t + dt)
        here = np.hypot(*(now - robot_xy).T)
        there = np.hypot(*(nxt - robot_xy).T)
        self.waited += np.where((there < GIVE_WAY_DISTANCE) & (there < here), dt, 0.0)

    def update(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Move every person to where their route puts them at data.time, on the ground.

        The ground is probed from 1.5 m above the person's last footing, so that people walk
        up ramps and stairs but under roofs, never onto them.
        """
        if not self._mocap_ids:
            return
        geomid = np.zeros(1, dtype=np.int32)
        for mocap, (x, y) in zip(self._mocap_ids, self.positions(data.time), strict=True):
            footing = data.mocap_pos[mocap][2] - PERSON_HEIGHT / 2
            ground = _ground_height(model, data, x, y, footing + STEP_UP, geomid)
            data.mocap_pos[mocap] = (x, y, ground + PERSON_HEIGHT / 2)


def _ground_height(model, data, x: float, y: float, probe_from: float,
                   geomid: np.ndarray) -> float:
    dist = mujoco.mj_ray(model, data, np.array([x, y, probe_from]),
                         np.array([0.0, 0.0, -1.0]), _WORLD_ONLY, 1, -1, geomid)
    return probe_from - dist if dist >= 0 else 0.0


@dataclass(frozen=True)
class DetectorConfig:
    max_range: float = 20.0
    horizontal_fov_deg: float = 110.0  # ZED 2i
    position_noise_std: float = 0.05  # m, grows linearly with range (x range/10)
    miss_probability: float = 0.05


def detect_people(model: mujoco.MjModel, data: mujoco.MjData, people_xy: np.ndarray,
                  rng: np.random.Generator, config: DetectorConfig | None = None) -> np.ndarray:
    """Noisy base-frame (x, y, z) of the people the front camera sees, (k, 3).

    A person is seen when inside the horizontal field of view and range, and the line of sight
    from the camera to their torso is not blocked by the static world.
    """
    cfg = config or DetectorConfig()
    cam = model.site(rc.FRONT_CAMERA_SITE).id
    cam_pos, cam_rot = data.site_xpos[cam], data.site_xmat[cam].reshape(3, 3)
    base = model.body(rc.BASE_BODY).id
    base_pos, base_rot = data.xpos[base], data.xmat[base].reshape(3, 3)
    seen = []
    geomid = np.zeros(1, dtype=np.int32)
    for x, y in people_xy:
        torso = np.array([x, y, cam_pos[2]])
        offset = torso - cam_pos
        distance = float(np.linalg.norm(offset))
        local = cam_rot.T @ offset
        bearing = np.degrees(np.arctan2(local[1], local[0]))
        if distance > cfg.max_range or abs(bearing) > cfg.horizontal_fov_deg / 2:
            continue
        hit = mujoco.mj_ray(model, data, cam_pos, offset / distance, _WORLD_ONLY, 1, -1, geomid)
        if 0 <= hit < distance - PERSON_RADIUS or rng.random() < cfg.miss_probability:
            continue
        noisy = torso + rng.normal(0.0, cfg.position_noise_std * max(1.0, distance / 10), 3)
        seen.append(base_rot.T @ (noisy - base_pos))
    return np.array(seen).reshape(-1, 3)
