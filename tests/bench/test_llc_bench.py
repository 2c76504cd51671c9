"""`citynav bench llc` scoring: the command grid and the tracking errors, on hand-made logs."""

import numpy as np
import pytest

from bench.llc import (
    FLAT_COLUMN_END,
    FLAT_START_LEVEL,
    command_grid,
    cot_by_joint_friction,
    crossed_and_fell_per_level,
    falls_by_cause,
    falls_by_command_speed,
    falls_by_speed_before,
    falls_by_terrain,
    falls_by_tile_at_fall,
    flat_headings,
    followed_mean,
    highest_level_crossed,
    monotone_success,
    speed_before_fall,
    tracking_errors,
    wheel_friction_cot,
    wilson_interval,
)
from bench.llc_falls import error_before_falls, fall_overlap
from policies.llc.training.terrain import BORDER, LEVELS, TILE, TYPES
from sim.robot import constants as rc


def test_grid_spans_the_issue_ranges_with_both_turning_directions():
    grid = command_grid()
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
    commands = np.array([[1.0, 0.0, 1.0], [0.0, 0.6, 0.0]])
    lin, yaw = tracking_errors({"v": v, "omega": omega}, commands)
    assert lin == pytest.approx([0.2, 0.3])
    assert yaw == pytest.approx([0.5, 0.0])


def test_tracking_is_taken_over_the_followed_samples_only():
    # 3 s: robot 0 tracks (1, 0, 0) exactly for 2 s, then falls and is reset at rest; its
    # error counts from 1 s to 2 s only: 0. Robot 1 is never followed after the first second.
    steps = int(3.0 / rc.LLC_DT)
    v, omega = np.zeros((steps, 2, 3)), np.zeros((steps, 2, 3))
    v[:int(2.0 / rc.LLC_DT), 0, 0] = 1.0
    followed = np.zeros((steps, 2), dtype=bool)
    followed[:int(2.0 / rc.LLC_DT) - 10, 0] = True  # the 5 Hz filter smears the fall's edge
    followed[:int(0.5 / rc.LLC_DT), 1] = True
    commands = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    lin, yaw = tracking_errors({"v": v, "omega": omega, "followed": followed}, commands)
    assert lin[0] == pytest.approx(0.0, abs=0.01) and yaw[0] == 0.0
    assert np.isnan(lin[1]) and np.isnan(yaw[1])
    # the same log taken whole counts the second after the fall: error 1 m/s there
    lin, _ = tracking_errors({"v": v, "omega": omega}, commands)
    assert lin[0] == pytest.approx(0.5, abs=0.01)


def test_followed_mean_by_hand():
    x = np.array([[1.0, 5.0], [3.0, 7.0], [8.0, 9.0]])
    keep = np.array([[True, False], [True, False], [False, False]])
    mean = followed_mean(x, keep)
    assert mean[0] == 2.0 and np.isnan(mean[1])


@pytest.mark.parametrize("command", command_grid().tolist() + [[1.5, 0.0, 0.0]])
def test_flat_headings_keep_each_ideal_path_on_the_flat_column(command):
    # the flat column is x 0..8 m, the border x < 0 is flat to -8 m (robots leaving the
    # terrain's inner half, x < -4 m, are followed no further); the bumpy column is x > 8 m
    assert TYPES[:2] == ("flat", "bumpy") and FLAT_COLUMN_END == TILE == 8.0
    vx, vy, wz = command
    yaw = flat_headings(np.array([command]))[0]
    # the path of a robot that tracks exactly for 10 s from its start (tile centre +-0.3 m)
    x, y = TILE / 2, (FLAT_START_LEVEL + 0.5) * TILE
    for _ in range(int(10.0 / rc.LLC_DT)):
        c, s = np.cos(yaw), np.sin(yaw)
        x, y = x + (c * vx - s * vy) * rc.LLC_DT, y + (s * vx + c * vy) * rc.LLC_DT
        yaw += wz * rc.LLC_DT
        assert -BORDER / 2 + 0.3 < x < FLAT_COLUMN_END - 0.3
        assert 0.3 < y < LEVELS * TILE - 0.3


def test_flat_headings_by_hand():
    # forward: heading +y; sideways left: heading 0, so that body +y is world +y;
    # turning clockwise while driving: heading -y, the circle's centre at -x
    yaws = flat_headings(np.array([[1.0, 0.0, 0.0], [0.0, 0.6, 0.0], [1.0, 0.0, -1.0],
                                   [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]))
    assert yaws == pytest.approx([np.pi / 2, 0.0, -np.pi / 2, -np.pi / 2, np.pi / 2])


def test_wheel_friction_floor_of_the_cot():
    # 1.4 m/s on 0.14 m wheels is 10 rad/s; C1 = 0.1 Nms/rad, C2 = 0.3 Nm dissipate
    # (1.0 + 0.3) Nm x 10 rad/s = 13 W per wheel, 52 W in all; 50 kg: 52 / (50 g 1.4)
    floor = wheel_friction_cot(np.array([1.4]), np.array([0.1]), np.array([0.3]), 50.0)
    assert rc.WHEEL_RADIUS == 0.14
    assert floor[0] == pytest.approx(52.0 / (50.0 * 9.81 * 1.4))
    # frictionless joints roll for free
    assert wheel_friction_cot(np.array([1.4]), np.zeros(1), np.zeros(1), 50.0)[0] == 0.0


def test_cot_is_split_by_the_robots_joint_friction():
    # three robots, two samples each; C1 0.05 and 0.15 lie under and over the 0.1 split,
    # 0.1 itself counts as high. Robot 0's second sample was not moving: left out
    cot = np.array([[0.08, 0.12, 0.10],
                    [0.50, 0.14, 0.12]])
    moving = np.array([[True, True, True],
                       [False, True, True]])
    low, high = cot_by_joint_friction(cot, moving, np.array([0.05, 0.15, 0.1]), 0.1)
    assert low == pytest.approx(0.08)
    assert high == pytest.approx((0.12 + 0.10 + 0.14 + 0.12) / 4)
    # a half without robots reads NaN, not 0
    low, high = cot_by_joint_friction(cot, moving, np.array([0.2, 0.2, 0.2]), 0.1)
    assert np.isnan(low) and high == pytest.approx(np.mean([0.08, 0.12, 0.10, 0.14, 0.12]))


def test_falls_are_counted_per_terrain_type_drawn():
    # five episodes: two on flat (one fell), three on stairs_up (two fell); no other type drawn
    types = np.array([TYPES.index("flat"), TYPES.index("stairs_up"), TYPES.index("flat"),
                      TYPES.index("stairs_up"), TYPES.index("stairs_up")])
    fell = np.array([False, True, True, True, False])
    assert falls_by_terrain(types, fell) == {"flat": [1, 2], "stairs_up": [2, 3]}


def test_falls_are_counted_per_band_of_commanded_speed():
    # planar speeds 0, 0.6, hypot(0.6, 0.8) = 1.0 (the band's lower edge), 1.5, 1.9, 2.5 and
    # hypot(2.5, 1.2) = 2.77, the fastest draw; the last three fell
    commands = np.array([[0.0, 0.0, 1.0], [-0.6, 0.0, 0.0], [0.6, 0.8, 0.0], [1.5, 0.0, 0.0],
                         [0.0, -1.9, 0.0], [2.5, 0.0, -1.5], [-2.5, 1.2, 0.0]])
    fell = np.array([False, False, False, False, True, True, True])
    assert falls_by_command_speed(commands, fell) == {
        "<1": [0, 2], "1-1.5": [0, 1], "1.5-2": [1, 2], ">=2": [2, 2]}


def test_a_flip_is_a_flip_whatever_else_touched():
    # (base_contact, flipped, low) per fall: a flip that also hit the base counts once, as a
    # flip; base contact with the base low is bottoming out; low alone is the third kind
    causes = np.array([[False, True, False], [True, True, True], [True, False, True],
                       [True, False, False], [False, False, True], [False, True, True]])
    assert falls_by_cause(causes) == {"flipped": 3, "base_contact": 2, "low": 1}
    assert falls_by_cause(np.zeros((0, 3), bool)) == {"flipped": 0, "base_contact": 0, "low": 0}


def test_the_speed_before_a_fall_tells_an_edge_met_at_speed_from_a_robot_held_back():
    # 50 Hz: the second before a fall is 50 steps. Robot 0 drives (1.2, 1.6) = 2.0 m/s until
    # it falls at step 80; robot 1 crawls at 0.5 m/s (steps 0-59), then 1.0 (60-99) and falls
    # at step 100: (10 x 0.5 + 40 x 1.0) / 50 = 0.9; robot 2 falls at step 20, after 20 steps
    # at 3.0; robot 3 does not fall
    v = np.zeros((200, 4, 3))
    v[:, 0, :2] = [1.2, 1.6]
    v[:60, 1, 0], v[60:, 1, 0] = 0.5, 1.0
    v[:, 2, 1] = -3.0
    fell_at = np.array([80, 100, 20, 200])
    before = speed_before_fall(v, fell_at, np.array([0, 1, 2]))
    assert before == pytest.approx([2.0, 0.9, 3.0])
    # commanded 2.5 (2.0 is 80 % of it: at speed), 2.0 (0.9 is 45 %), 4.0 (3.0 is exactly 75 %)
    assert falls_by_speed_before(before, np.array([2.5, 2.0, 4.0])) == {
        "at_speed": 2, "held_back": 1}
    assert falls_by_speed_before(np.zeros(0), np.zeros(0)) == {"at_speed": 0, "held_back": 0}


def test_falls_are_placed_on_the_tile_under_the_robot():
    # columns are types, rows levels, 8 m tiles: (3.0, 75.0) is flat level 9, (60.0, 4.0)
    # stairs_down (column 7, 56..64 m) level 0, (33.0, 41.0) and (36.0, 2.0) step_up
    # (column 4, 32..40 m); (-2.0, 10.0) and (20.0, 81.0) lie on the border (x < 0; y > 80)
    assert TILE == 8.0 and LEVELS == 10 and TYPES[0] == "flat" and TYPES[7] == "stairs_down"
    xy = np.array([[3.0, 75.0], [60.0, 4.0], [33.0, 41.0], [-2.0, 10.0], [20.0, 81.0],
                   [36.0, 2.0]])
    assert falls_by_tile_at_fall(xy) == {"flat": 1, "step_up": 2, "stairs_down": 1,
                                         "border": 2}


def test_monotone_fit_pools_a_level_that_fewer_robots_cross_than_harder_ones():
    # a slope probe of 10 robots per level: level 4's 4 of 10 lies below
    # the harder levels' 8 8 6 10 9; pooled with them, 45 of 60 = 0.75 from level 4 on
    crossed, robots = np.array([10, 10, 10, 9, 4, 8, 8, 6, 10, 9]), np.full(10, 10)
    fit = monotone_success(crossed, robots)
    assert fit == pytest.approx([1.0, 1.0, 1.0, 0.9] + [0.75] * 6)
    assert highest_level_crossed(crossed, robots) == 9  # the first-below-half rule said 3


def test_a_crossing_counts_robots_that_crossed_fell_or_stalled_per_level():
    # six robots, two per level 0-2, 100 steps: level 0 both cross; level 1 one crosses and
    # one stalls at a riser (no fall, 1.2 m); level 2 one falls after 3 m (not a crossing)
    # and one falls at 1 m
    levels = np.array([0, 0, 1, 1, 2, 2])
    log = {"steps": 100, "fell_at": np.array([100, 100, 100, 100, 80, 30]),
           "travelled": np.array([2.6, 4.0, 2.5, 1.2, 3.0, 1.0])}
    crossed, fell = crossed_and_fell_per_level(log, levels)
    assert crossed.tolist() == [2, 1, 0] + [0] * (LEVELS - 3)
    assert fell.tolist() == [0, 0, 2] + [0] * (LEVELS - 3)


def test_monotone_fit_keeps_a_real_limit_and_weights_levels_by_their_robots():
    # 3 of 10 at level 2 pooled with 6 of 10 at level 3: 0.45, below half from level 2 on
    crossed, robots = np.array([10, 8, 3, 6, 2, 0, 0, 0, 0, 0]), np.full(10, 10)
    assert monotone_success(crossed, robots) == pytest.approx(
        [1.0, 0.8, 0.45, 0.45, 0.2, 0, 0, 0, 0, 0])
    assert highest_level_crossed(crossed, robots) == 1
    # 4 of 10 and 7 of 10 pool to 0.55: both levels pass
    assert highest_level_crossed(np.array([10, 8, 4, 7, 1, 0, 0, 0, 0, 0]), robots) == 3
    # unequal counts: 1 of 4 and 5 of 6 pool to 6 of 10 (an unweighted mean would be 0.54)
    assert monotone_success(np.array([4, 1, 5]), np.array([4, 4, 6])) == pytest.approx(
        [1.0, 0.6, 0.6])
    # nothing crossed at all
    assert highest_level_crossed(np.zeros(10, int), robots) == -1


def test_wilson_interval_of_a_fall_rate():
    # 7 of 100, z = 1.96: center (0.07 + 0.0192) / 1.0384 = 0.0859, half-width
    # 1.96 / 1.0384 x sqrt(0.07 x 0.93 / 100 + 3.8416 / 40000) = 0.0516
    lo, hi = wilson_interval(7, 100)
    assert (lo, hi) == (pytest.approx(0.0343, abs=2e-4), pytest.approx(0.1375, abs=2e-4))
    # no fall in 100 episodes does not show a 2 % target met: the interval reaches 3.7 %
    lo, hi = wilson_interval(0, 100)
    assert lo == 0.0 and hi == pytest.approx(0.037, abs=1e-3)


def test_falls_are_split_into_shared_and_each_policys_own():
    student = np.array([True, True, False, False])
    teacher = np.array([True, False, True, False])
    assert fall_overlap(student, teacher) == {"shared": [0], "student_only": [1],
                                              "teacher_only": [2]}


def test_the_label_error_is_averaged_over_windows_before_each_fall():
    # robot 0 falls at step 30, robot 1 at step 3; error = the step index for robot 0, 1 for
    # robot 1. Window (0.1, 0) s: steps 26..30 of robot 0 (mean 28) and 0..3 of robot 1.
    steps = 40
    error = np.stack([np.arange(steps, dtype=float), np.ones(steps)], axis=1)
    fell_at = np.array([30, 3])
    last, before = error_before_falls(error, fell_at, [0, 1], ((0.1, 0.0), (0.5, 0.1)))
    assert last == pytest.approx((26 + 27 + 28 + 29 + 30 + 4 * 1) / 9)
    # (0.5, 0.1) s: steps 6..25 of robot 0 (mean 15.5); robot 1 has none before its start
    assert before == pytest.approx(15.5)
    assert error_before_falls(error, fell_at, [], ((0.1, 0.0),)) == [None]
