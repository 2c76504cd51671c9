"""The conventional navigator (app/autonomy/planner.py) on the SPL benchmark's robots.

Each robot gets its own PlannerNavigator, as the mission runner builds it, and a robot-centric
ElevationMap that is filled every tick with the true heights of its world around it (the
static height grid and its moving boxes): perfect perception, the same ground truth the HLC's
scans are read from, so that the two navigators are compared on navigation alone. No people:
an empty PeopleBuffer. The one waypoint is the goal (WP1 = WP2 = goal, final).
"""

import math

import numpy as np

from app.autonomy.anchor_pursuit import Waypoints
from app.autonomy.elevation_map import ElevationMap
from app.autonomy.navigator import NavigatorInput
from app.autonomy.people_buffer import PeopleBuffer
from app.autonomy.planner import PlannerNavigator
from policies.hlc.training.full_env import FullSimEnv

KNOWN_VARIANCE = 1e-4  # m^2: a cell measured exactly (the map's pose variance floor)


def true_elevation(emap: ElevationMap, env: FullSimEnv, robot: int, t: float) -> None:
    """Centre `emap` on the robot and set every cell to its world's true height there."""
    a = env.index.base_qpos_adr
    x, y = env.qpos[robot, a:a + 2]
    emap.move_to(x, y)
    centres = emap.cell_centers().reshape(1, -1, 2)
    emap.height[:] = env.heights(centres, [robot])[0].reshape(emap.height.shape)
    emap.variance[:] = KNOWN_VARIANCE
    emap.stamp[:] = t
    emap.last_stamp = t


def pose_matrix(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    pose = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    pose[:2, :2] = [[c, -s], [s, c]]
    pose[:3, 3] = (x, y, z)
    return pose


class PlannerDriver:
    """n PlannerNavigators with perfect elevation maps; commands for the active robots."""

    name = "planner"

    def __init__(self, num_robots: int):
        self.navigators = [PlannerNavigator() for _ in range(num_robots)]
        self.maps = [ElevationMap() for _ in range(num_robots)]
        self.people = PeopleBuffer()
        self.goals = np.zeros((num_robots, 2))

    def reset(self, env: FullSimEnv, goals: np.ndarray) -> None:
        self.goals = np.asarray(goals, float).copy()
        for nav in self.navigators:
            nav.reset()
        self.maps = [ElevationMap() for _ in self.navigators]

    def commands(self, env: FullSimEnv, active: np.ndarray, t: float) -> np.ndarray:
        out = np.zeros((env.num_envs, 3))
        a = env.index.base_qpos_adr
        yaw, speed = env.yaw, np.hypot(*env.base_velocity[:, :2].T)
        for i in np.flatnonzero(active):
            true_elevation(self.maps[i], env, i, t)
            goal = (float(self.goals[i, 0]), float(self.goals[i, 1]))
            x, y, z = env.qpos[i, a:a + 3]
            nav = NavigatorInput(t, pose_matrix(x, y, z, yaw[i]), Waypoints(goal, goal, True),
                                 True, self.maps[i], self.people, float(speed[i]))
            out[i] = self.navigators[i].step(nav).command
        return out
