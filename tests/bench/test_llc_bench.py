"""`citynav bench llc` scoring: the command grid and the tracking errors, on hand-made logs."""

import numpy as np
import pytest

from bench.llc import _grid, _tracking, falls_by_terrain, wheel_friction_cot
from policies.llc.terrain import TYPES
from sim.robot import constants as rc


def test_grid_spans_the_issue_ranges_with_both_turning_directions():
    grid = _grid()
    assert len(grid) == 45
    assert grid[:, 0].min() == -1.0 and grid[:, 0].max() == 2.5
    assert set(grid[:, 1]) == {-0.6, 0.0, 0.6} and set(grid[:, 2]) == {-1.0, 0.0, 1.0}


def test_tracking_errors_of_constant_velocities():
    # 3 s at 50 Hz; robot 0 drives 1.2 m/s and turns 0.5 rad/s for (1, 0, 1): errors 0.2 and
    # 0.5; robot 1 slides 0.3 m/s sideways for (0, 0.6, 0): error |(0, 0.3) - (0, 0.6)| = 0.3
    steps = int(3.0 / rc.LLC_DT)
    v = np.zeros((steps, 2, 3))
    omega = np.zeros((steps, 2, 3))
    v[:, 0, 0], omega[:, 0, 2] = 1.2, 0.5
    v[:, 1, 1] = 0.3
    lin, yaw = _tracking({"v": v, "omega": omega}, np.array([[1.0, 0.0, 1.0], [0.0, 0.6, 0.0]]))
    assert lin == pytest.approx([0.2, 0.3])
    assert yaw == pytest.approx([0.5, 0.0])


def test_wheel_friction_floor_of_the_cot():
    # 1.4 m/s on 0.14 m wheels is 10 rad/s; C1 = 0.1 Nms/rad, C2 = 0.3 Nm dissipate
    # (1.0 + 0.3) Nm x 10 rad/s = 13 W per wheel, 52 W in all; 50 kg: 52 / (50 g 1.4)
    floor = wheel_friction_cot(np.array([1.4]), np.array([0.1]), np.array([0.3]), 50.0)
    assert rc.WHEEL_RADIUS == 0.14
    assert floor[0] == pytest.approx(52.0 / (50.0 * 9.81 * 1.4))
    # frictionless joints roll for free
    assert wheel_friction_cot(np.array([1.4]), np.zeros(1), np.zeros(1), 50.0)[0] == 0.0


def test_falls_are_counted_per_terrain_type_drawn():
    # five episodes: two on flat (one fell), three on stairs_up (two fell); no other type drawn
    types = np.array([TYPES.index("flat"), TYPES.index("stairs_up"), TYPES.index("flat"),
                      TYPES.index("stairs_up"), TYPES.index("stairs_up")])
    fell = np.array([False, True, True, True, False])
    assert falls_by_terrain(types, fell) == {"flat": [1, 2], "stairs_up": [2, 3]}
