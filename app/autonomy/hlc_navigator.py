"""The learned navigator (`hlc`): the committed HLC policy on the robot's own view.

It fills the HLC's observation layout (policies/hlc/layout.py) exactly as training does, from
what the robot has: the elevation map with the people buffer's height offsets (the paper's
safety layer: a person reads as an obstacle), the estimated pose, the route's two waypoints and
the LLC's hidden state. Unknown map cells read as the ground under the robot.
"""

import numpy as np

from app.autonomy.navigator import NavigatorInput, NavigatorOutput, clip_command
from policies.hlc.layout import scan_points
from policies.hlc.observation import HLCObserver
from policies.hlc.policy import HLCPolicy
from policies.observations import to_map_frame

NOMINAL_BASE_HEIGHT = 0.55  # m above the ground, for a robot whose footprint is unmapped
FOOTPRINT = np.array([[x, y] for x in (-0.3, 0.0, 0.3) for y in (-0.26, 0.0, 0.26)])


class HLCNavigator:
    name = "hlc"

    def __init__(self, policy: HLCPolicy | None = None):
        self.policy = policy or HLCPolicy.load()
        self.observer = HLCObserver(1)
        self.started = False

    def reset(self) -> None:
        self.started = False

    def step(self, nav: NavigatorInput) -> NavigatorOutput:
        x, y, yaw = nav.xy_yaw
        xy = np.array([[x, y]])
        if not self.started:  # a new goal: the position buffer starts here
            self.observer.reset([0], xy)
            self.started = True
        points = scan_points(xy, np.array([yaw]))[0]
        heights = nav.elevation.sample(points) + nav.people.offsets(points, nav.t)
        ground = self._ground(nav, x, y, yaw)
        scan = np.where(np.isfinite(heights), heights - ground, 0.0)
        obs = self.observer.observe(scan[None], xy, np.array([yaw]), np.array([nav.waypoints.wp1]),
                                    np.array([nav.waypoints.wp2]), nav.llc_hidden)
        command = clip_command(self.policy.act(obs)[0])
        self.observer.record_action(command[None])
        return NavigatorOutput(command)

    @staticmethod
    def _ground(nav: NavigatorInput, x: float, y: float, yaw: float) -> float:
        under = nav.elevation.sample(to_map_frame(FOOTPRINT, x, y, yaw))
        if np.isfinite(under).any():
            return float(np.nanmedian(under))
        return float(nav.pose[2, 3]) - NOMINAL_BASE_HEIGHT
