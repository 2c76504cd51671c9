"""The conventional navigator: traversability filters, grid search, path following."""

import math

import numpy as np
import pytest

from app.autonomy.anchor_pursuit import Waypoints
from app.autonomy.elevation_map import ElevationMap
from app.autonomy.localization import pose_from_xyz_rpy
from app.autonomy.navigator import COMMAND_LIMITS, NavigatorInput
from app.autonomy.people_buffer import PeopleBuffer
from app.autonomy.planner import (
    LETHAL,
    PlannerConfig,
    PlannerNavigator,
    cell_costs,
    lookahead_point,
    people_mask,
    plan_path,
    shortcut,
)
from app.autonomy.traversability import TraversabilityConfig, assess

RES = 0.05  # elevation map cell
N = 160  # 8 m map


def grid_of(height: np.ndarray, people: np.ndarray | None = None):
    """Traversability of a height layer whose cell (0, 0) corner is at (-4, -4)."""
    mask = np.zeros(height.shape, bool) if people is None else people
    return assess(height, np.array([-4.0, -4.0]), RES, mask, TraversabilityConfig())


def xs() -> np.ndarray:
    """Map x of each elevation cell centre, (N, N) (axis 0 is x)."""
    return np.broadcast_to((np.arange(N) * RES + RES / 2 - 4.0)[:, None], (N, N))


def test_a_curb_is_traversable_but_flagged_and_a_wall_is_lethal():
    curb = np.where(xs() > 1.0, 0.12, 0.0)  # a 12 cm curb at x = 1 m
    grid = grid_of(curb)
    row = grid.cell_of((1.0, 0.0))[0]
    assert not grid.lethal.any()
    assert grid.curb[row, 40] and not grid.curb[5, 40]
    # A 50 cm wall over x in [0.85, 1.15]: its faces are lethal (10 cm cells pool their
    # highest point, the step filter spans 3 cells), so lethal cells start at x = 0.7 m
    wall = grid_of(np.where(np.abs(xs() - 1.0) < 0.15, 0.5, 0.0))
    assert wall.lethal[grid.cell_of((0.75, 0.0))] and wall.lethal[grid.cell_of((1.25, 0.0))]
    assert not wall.lethal[grid.cell_of((0.65, 0.0))]
    assert wall.clearance[grid.cell_of((0.0, 0.0))] == pytest.approx(0.7)


def test_slopes_beyond_the_llc_are_lethal():
    for degrees, lethal in ((15.0, False), (32.0, True)):
        ramp = np.tan(np.radians(degrees)) * xs()
        grid = grid_of(ramp)
        assert grid.lethal[20:-20, 20:-20].all() == lethal, degrees


def test_people_cells_are_lethal_and_unknown_cells_are_not():
    people = np.zeros((N, N), bool)
    people[80:90, 80:90] = True
    height = np.zeros((N, N))
    height[:, :20] = np.nan  # never seen
    grid = grid_of(height, people)
    assert grid.lethal[42, 42] and not grid.lethal[10, 5]
    assert grid.unknown[10, 5] and not grid.unknown[42, 42]


def test_the_path_goes_through_the_gap_of_a_wall():
    height = np.zeros((N, N))
    height[78:82, :] = 1.0  # a wall across x = 0 ...
    height[78:82, 60:100] = 0.0  # ... with a 2 m gap at y in [-1, 1]
    grid = grid_of(height)
    path, blocked = plan_path(grid, (-2.0, -2.5), (2.0, -2.5), PlannerConfig())
    assert not blocked
    crossing = path[np.argmin(np.abs(path[:, 0]))]
    assert -1.0 + 0.33 <= crossing[1] <= 1.0 - 0.33  # through the gap, clear of its sides
    assert np.hypot(*(path[-1] - (2.0, -2.5))) < 0.1


def test_no_way_through_is_blocked_and_a_lethal_goal_snaps_to_a_safe_cell():
    height = np.zeros((N, N))
    height[78:82, :] = 1.0  # a wall across the whole map
    grid = grid_of(height)
    path, blocked = plan_path(grid, (-2.0, 0.0), (2.0, 0.0), PlannerConfig())
    assert blocked and not len(path)
    # A goal on the wall itself: the best safe cell within 1 m of it, on the robot's side
    path, blocked = plan_path(grid, (-2.0, 0.0), (0.0, 0.0), PlannerConfig())
    assert not blocked
    assert -1.0 <= path[-1][0] <= -0.33 and abs(path[-1][1]) < 0.15


def test_costs_grow_towards_obstacles_and_are_lethal_inside_the_robot_radius():
    height = np.zeros((N, N))
    height[78:82, :] = 1.0
    grid = grid_of(height)
    cfg = PlannerConfig()
    cost = cell_costs(grid, cfg)
    near, far = grid.cell_of((-0.65, 0.0)), grid.cell_of((-2.5, 0.0))  # lethal from -0.2
    assert cost[far] == pytest.approx(1.0)
    assert 1.0 < cost[near] < LETHAL
    assert cost[grid.cell_of((-0.45, 0.0))] == LETHAL  # 0.3 m clear: inside the radius


def test_string_pulling_straightens_a_staircase_in_open_ground():
    staircase = np.array([(k, k // 2) for k in range(20)])
    out = shortcut(staircase, np.ones((30, 30)))
    assert len(out) == 2 and (out[0] == staircase[0]).all() and (out[-1] == staircase[-1]).all()


def test_lookahead_point_by_hand():
    track = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])
    # from (1, 0.5): projection at s = 1; 1.5 m further is 0.5 m up the second segment
    np.testing.assert_allclose(lookahead_point(track, np.array([1.0, 0.5]), 1.5), [2.0, 0.5])
    np.testing.assert_allclose(lookahead_point(track, np.array([1.0, 0.5]), 10.0), [2.0, 2.0])


def _input(yaw: float, wp1, final=False) -> NavigatorInput:
    emap = ElevationMap()
    emap.height[:] = 0.0  # flat ground all around
    return NavigatorInput(0.0, pose_from_xyz_rpy(0.0, 0.0, 0.6, 0.0, 0.0, yaw),
                          Waypoints(wp1, wp1, True), final, emap, PeopleBuffer(), 0.0)


def test_the_follower_turns_on_the_spot_when_the_way_lies_behind():
    nav = PlannerNavigator()
    out = nav.step(_input(math.pi, (3.0, 0.0)))
    assert out.command[0] == 0.0 and out.command[2] != 0.0


def test_commands_ramp_up_and_stay_in_the_bounded_action_space():
    nav = PlannerNavigator()
    speeds = [nav.step(_input(0.0, (3.0, 0.0))).command for _ in range(30)]
    assert speeds[0][0] == pytest.approx(PlannerConfig().acceleration * 0.1)  # one tick's worth
    assert speeds[-1][0] == pytest.approx(PlannerConfig().cruise_speed)
    for cmd in speeds:
        for value, (lo, hi) in zip(cmd, COMMAND_LIMITS.values(), strict=True):
            assert lo <= value <= hi


def test_people_are_lethal_out_to_the_buffer_radius_plus_the_margin_in_every_direction():
    people = PeopleBuffer()
    people.update(np.array([[1.0, 0.0]]), stamp=0.0)
    emap = ElevationMap()
    mask = people_mask(people, emap.cell_centers(), 0.0, margin=0.4)
    centres = emap.cell_centers()[mask]
    distance = np.hypot(centres[:, 0] - 1.0, centres[:, 1])
    assert distance.max() <= 0.9 and distance.max() > 0.85  # 0.5 m buffer + 0.4 m
    # round, not a diamond: the cell 0.8 m off diagonally is inside
    i, j = np.floor((np.array([1.0 + 0.56, 0.56]) - emap.origin) / 0.05).astype(int)
    assert mask[i, j]
    assert not people_mask(people, emap.cell_centers(), 10.0, margin=0.4).any()  # faded
