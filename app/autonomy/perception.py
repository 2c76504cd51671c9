"""Onboard perception on its own thread: localization, the elevation map and the people buffer.

Each sweep is handed over at the end of the tick that completed it and processed while the
loop simulates the next tick (KISS-ICP and MuJoCo release the GIL, so the two cores share
the work). The loop then uses the estimate of the previous sweep carried to the present by
odometry, as a robot does with a localizer that takes tens of milliseconds; the map and the
buffer it reads are snapshots that the next update leaves untouched.
"""

from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from app.autonomy.elevation_map import ElevationMap
from app.autonomy.localization import Estimate, Localizer, PrescanMap, Status, register_once
from app.autonomy.odometry import OdometryIncrement
from app.autonomy.people_buffer import PeopleBuffer, base_to_map
from sim.sensors import FRONT_DOME, REAR_DOME, VLP16, LidarScan


class LocalizationFailed(RuntimeError):
    pass


@dataclass(frozen=True)
class Perceived:
    """What perception made of one sweep."""

    estimate: Estimate
    odometry_pose: np.ndarray
    """(4, 4) odometry pose at the sweep's end: the estimate is carried forward from it."""
    elevation: ElevationMap
    people: PeopleBuffer
    localization_ms: float
    mapping_ms: float


class Perception:
    def __init__(self, prescan: PrescanMap, mounts: dict[str, np.ndarray],
                 localizer_factory=Localizer):
        self.prescan, self.mounts = prescan, mounts
        self.localizer_factory = localizer_factory
        self.localizer: Localizer | None = None
        self.elevation, self.people = ElevationMap(), PeopleBuffer()
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="perception")
        self._pending: Future | None = None

    def initialize(self, scan: LidarScan, guess: np.ndarray) -> Estimate:
        """Global registration of the first sweep from the operator's initial guess."""
        mount = self.mounts[VLP16.name]
        pose, health, status = register_once(self.prescan, scan.points, guess @ mount)
        if status is Status.LOST:
            raise LocalizationFailed(f"cannot localize at the start (fitness {health.fitness:.2f}"
                                     " against the prescan): is the robot where the site says?")
        base = pose @ np.linalg.inv(mount)
        self.localizer = self.localizer_factory(self.prescan, base, mount)
        return Estimate(base, status, health, True)

    def submit(self, scans: dict[str, LidarScan], increment: OdometryIncrement,
               people_base: np.ndarray, t: float, odometry_pose: np.ndarray) -> None:
        """Start on this tick's sweeps (the previous result must have been collected)."""
        self._pending = self._pool.submit(self._process, scans, increment, people_base, t,
                                          odometry_pose)

    def collect(self) -> Perceived | None:
        """The result of the sweep submitted last (waits for it), or None if there is none."""
        if self._pending is None:
            return None
        pending, self._pending = self._pending, None
        return pending.result()

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)

    def _process(self, scans, increment, people_base, t, odometry_pose) -> Perceived:
        # Localize the top sweep against the prescan, odometry as the prior
        top = scans[VLP16.name]
        estimate = self.localizer.update(top.points, top.timestamps, increment)
        pose = estimate.pose
        # Elevation map from the dome sweeps, placed with the new estimate
        mapping_ms = 0.0
        for spec in (FRONT_DOME, REAR_DOME):
            if spec.name in scans:
                mount = self.mounts[spec.name]
                self.elevation.update_scan(
                    scans[spec.name].points, scans[spec.name].timestamps, pose @ mount,
                    np.linalg.inv(mount) @ increment.delta @ mount, pose[:3, 3], t)
                mapping_ms += self.elevation.update_ms
        # People: the camera's detections into the buffer, in the map frame
        self.people.update(base_to_map(people_base, pose)[:, :2], t)
        return Perceived(estimate, odometry_pose, self.elevation.snapshot(),
                         self.people.snapshot(), estimate.ms, mapping_ms)
