"""The navigator interface: what the mission runner asks of a local controller at 10 Hz.

A navigator turns the robot's estimated pose, the two route waypoints (WP1, WP2, map frame) and
the robot-centric elevation map with its people buffer into a base-frame velocity command
(v_x, v_y, omega_z). Two kinds plug in: `planner` (the conventional baseline, `planner.py`) and
`hlc` (the learned policy). `blocked` tells the runner that no safe way to WP1 exists now.
"""

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from app.autonomy.anchor_pursuit import Waypoints
from app.autonomy.elevation_map import ElevationMap
from app.autonomy.people_buffer import PeopleBuffer

COMMAND_LIMITS = {"v_x": (-1.0, 2.0), "v_y": (-0.75, 0.75), "omega_z": (-1.25, 1.25)}
"""The paper's bounded action space (Supplementary "Bounded Action Space"); inside the LLC's
trained command ranges."""


@dataclass(frozen=True)
class NavigatorInput:
    t: float
    pose: np.ndarray
    """(4, 4) estimated base pose, map frame."""
    waypoints: Waypoints
    final: bool
    """WP1 is the mission's last goal: stop there."""
    elevation: ElevationMap
    people: PeopleBuffer
    speed: float
    """m/s: estimated horizontal speed (odometry)."""
    llc_hidden: np.ndarray | None = None
    """(1, 256) the LLC's GRU state after its last step (the HLC observes it)."""

    @property
    def xy_yaw(self) -> tuple[float, float, float]:
        return float(self.pose[0, 3]), float(self.pose[1, 3]), \
            math.atan2(self.pose[1, 0], self.pose[0, 0])


@dataclass(frozen=True)
class NavigatorOutput:
    command: np.ndarray
    """(3,) v_x, v_y, omega_z in the base frame."""
    blocked: bool = False
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    """(k, 2) map-frame local path, for the view (empty when the navigator has none)."""


class Navigator(Protocol):
    name: str

    def reset(self) -> None:
        """Forget everything of the previous goal or mission."""

    def step(self, nav: NavigatorInput) -> NavigatorOutput:
        """One 10 Hz decision."""


def clip_command(command) -> np.ndarray:
    lo = np.array([r[0] for r in COMMAND_LIMITS.values()])
    hi = np.array([r[1] for r in COMMAND_LIMITS.values()])
    return np.clip(np.asarray(command, float), lo, hi)
