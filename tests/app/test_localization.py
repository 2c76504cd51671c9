import numpy as np
import pytest
from perception_scenes import Scanner, corridor_scene, open_scene, prescan_of

from app.autonomy.localization import (
    Localizer,
    LocalizerConfig,
    PrescanMap,
    Status,
    assess,
    grid_candidates,
    pose_from_xyz_rpy,
    register_once,
    transform,
    yaw_of,
)
from app.autonomy.odometry import OdometryIncrement

NO_MOTION = OdometryIncrement(delta=np.eye(4), covariance=np.zeros((6, 6)), dt=0.1)


@pytest.fixture(scope="module")
def open_world():
    boxes = open_scene()
    return PrescanMap.from_points(prescan_of(boxes, extent=20.0)), Scanner(boxes, seed=1)


@pytest.fixture(scope="module")
def corridor_world():
    boxes = corridor_scene(width=2.0)
    return PrescanMap.from_points(prescan_of(boxes, extent=20.0)), Scanner(boxes, seed=2)


def pose_error(truth, estimate):
    err = np.linalg.inv(truth) @ estimate
    return np.linalg.norm(err[:3, 3]), abs(np.degrees(yaw_of(err)))


def increment(delta):
    return OdometryIncrement(delta=delta, covariance=np.zeros((6, 6)), dt=0.1)


def test_registration_recovers_known_offset(open_world):
    prescan, scanner = open_world
    truth = pose_from_xyz_rpy(1.0, -0.5, 0.9, 0.0, 0.0, 0.3)
    scan = scanner.scan(truth)
    guess = truth @ pose_from_xyz_rpy(0.5, 0.0, 0.0, 0.0, 0.0, np.radians(3.0))
    pose, health, status = register_once(prescan, scan.points, guess)
    distance, yaw = pose_error(truth, pose)
    assert distance < 0.02 and yaw < 0.1
    assert status is Status.OK and health.fitness > 0.9 and health.rmse < 0.04


def test_corridor_is_flagged_and_open_square_is_not(open_world, corridor_world):
    for (prescan, scanner), flagged in ((open_world, False), (corridor_world, True)):
        for x, yaw in ((-4.0, 0.0), (0.0, 0.4), (5.0, -0.3)):
            truth = pose_from_xyz_rpy(x, 0.2, 0.9, 0.0, 0.0, yaw)
            points = transform(scanner.scan(truth).points, truth)
            health = assess(prescan, points, 0.2)
            threshold = LocalizerConfig().degeneracy_threshold
            assert (health.degeneracy < threshold) == flagged, (x, yaw, health.degeneracy)
            if flagged:  # the weak direction is the corridor's axis
                assert abs(health.direction[0]) > 0.95


def test_degenerate_scan_keeps_odometry_along_the_corridor(corridor_world):
    prescan, scanner = corridor_world
    truth = pose_from_xyz_rpy(2.0, 0.3, 0.9)
    # The prior is 0.3 m off along the corridor and 6 cm across it
    prior = pose_from_xyz_rpy(2.3, 0.24, 0.9)
    scan = scanner.scan(truth)
    estimate = Localizer(prescan, prior).update(scan.points, scan.timestamps, NO_MOTION)
    assert estimate.status is Status.DEGENERATE and estimate.accepted
    assert abs(estimate.direction[0]) > 0.95
    assert estimate.pose[0, 3] == pytest.approx(2.3, abs=0.02)  # along: odometry
    assert estimate.pose[1, 3] == pytest.approx(0.3, abs=0.02)  # across: the scan


def test_degenerate_status_holds_after_the_corridor_but_scans_correct(open_world):
    prescan, scanner = open_world
    truth = pose_from_xyz_rpy(1.0, -0.5, 0.9)
    scan = scanner.scan(truth)
    # a threshold above any scan: the first scan is degenerate
    localizer = Localizer(prescan, truth, config=LocalizerConfig(degeneracy_threshold=1.0,
                                                                 degenerate_hold_scans=2))
    assert localizer.update(scan.points, scan.timestamps, NO_MOTION).status is Status.DEGENERATE
    # back to the real threshold: two more scans keep the flag, the third clears it; the
    # held scans still correct a 5 cm prior error in every direction
    localizer.config.degeneracy_threshold = LocalizerConfig().degeneracy_threshold
    statuses = []
    for _ in range(3):
        off = localizer.pose @ pose_from_xyz_rpy(0.05, -0.05, 0.0)
        localizer.pose = off
        estimate = localizer.update(scan.points, scan.timestamps, NO_MOTION)
        statuses.append(estimate.status)
        assert pose_error(truth, estimate.pose)[0] < 0.02
    assert statuses == [Status.DEGENERATE, Status.DEGENERATE, Status.OK]


def test_tracking_with_motion_distortion(open_world):
    """A sweep taken while moving at 2 m/s and turning; deskewing with odometry fixes it."""
    prescan, scanner = open_world
    speed, turn, period = 2.0, 0.5, 0.1
    start = pose_from_xyz_rpy(-3.0, -2.0, 0.9, 0.0, 0.0, 0.2)

    def pose_at(t):
        return start @ pose_from_xyz_rpy(speed * t, 0.0, 0.0, 0.0, 0.0, turn * t)

    localizer = Localizer(prescan, pose_at(0.0))
    from sim.sensors import RotatingLidar

    lidar = RotatingLidar(scanner.spec, scanner.model, seed=3)
    for k in range(3):
        sweep_start = k * period
        lidar.reset(sweep_start)
        for step in range(40):  # the sweep accumulates over 2.5 ms physics steps
            t = sweep_start + step * period / 40
            scanner.place(pose_at(t))
            lidar.update(scanner.model, scanner.data, t)
        scanner.place(pose_at(sweep_start + period))
        scan = lidar.update(scanner.model, scanner.data, sweep_start + period)
        end = sweep_start + scan.timestamps.max()
        delta = np.linalg.inv(pose_at(end - period)) @ pose_at(end)
        estimate = localizer.update(scan.points, scan.timestamps, increment(delta))
        distance, yaw = pose_error(pose_at(end), estimate.pose)
        assert estimate.status is Status.OK and distance < 0.03 and yaw < 0.2


def test_kidnapping_gets_lost_then_relocalizes(open_world):
    prescan, scanner = open_world
    truth = pose_from_xyz_rpy(0.0, 1.0, 0.9, 0.0, 0.0, 0.1)
    localizer = Localizer(prescan, truth)
    scan = scanner.scan(truth)
    tracked = localizer.update(scan.points, scan.timestamps, NO_MOTION)
    assert tracked.status is Status.OK
    # Carried 2 m away and turned 25 degrees, while odometry saw nothing
    kidnapped = truth @ pose_from_xyz_rpy(1.5, -1.3, 0.0, 0.0, 0.0, np.radians(25.0))
    scan = scanner.scan(kidnapped)
    statuses = []
    for _ in range(localizer.config.max_rejections):
        estimate = localizer.update(scan.points, scan.timestamps, NO_MOTION)
        assert not estimate.accepted
        np.testing.assert_allclose(estimate.pose, tracked.pose, atol=1e-9)  # odometry only
        statuses.append(estimate.status)
    assert statuses[-1] is Status.LOST and Status.LOST not in statuses[:-1]
    estimate = localizer.update(scan.points, scan.timestamps, NO_MOTION)
    assert estimate.relocalized and estimate.status is Status.OK
    distance, yaw = pose_error(kidnapped, estimate.pose)
    assert distance < 0.05 and yaw < 0.5


def test_relocalization_grid_is_centred_and_complete():
    center = pose_from_xyz_rpy(10.0, 5.0, 1.0, 0.0, 0.0, 0.5)
    grid = grid_candidates(center, radius=1.0, step=1.0, yaw_deg=15.0, yaw_step_deg=15.0)
    assert len(grid) == 3 * 3 * 3
    assert any(np.allclose(c, center) for c in grid)
    yaws = {round(yaw_of(c), 6) for c in grid}
    assert yaws == {round(0.5 + d, 6) for d in np.radians([-15.0, 0.0, 15.0])}


def test_normals_are_those_of_the_faces(open_world):
    prescan, _ = open_world
    ground = np.abs(prescan.points[:, 2]) < 0.02
    ground &= np.linalg.norm(prescan.points[:, :2], axis=1) < 3.0
    assert np.percentile(np.abs(prescan.normals[ground, 2]), 5) > 0.99
    # the pole at (-4, 4): faces at x = -4 +- 0.2 have normals along x
    face = (np.abs(prescan.points[:, 0] + 4.2) < 0.01) & (np.abs(prescan.points[:, 1] - 4) < 0.1)
    face &= (prescan.points[:, 2] > 0.5) & (prescan.points[:, 2] < 1.5)
    assert face.any() and np.percentile(np.abs(prescan.normals[face, 0]), 5) > 0.99


def test_lost_in_a_corridor_relocalizes_across_it_and_keeps_odometry_along_it(corridor_world):
    prescan, scanner = corridor_world
    truth = pose_from_xyz_rpy(2.0, 0.3, 0.9, 0.0, 0.0, 0.05)
    localizer = Localizer(prescan, truth)
    localizer.status = Status.LOST  # e.g. after five rejected sweeps
    # Dead reckoning says 0.4 m further along the corridor, 0.5 m to the side, 8 deg off
    localizer.pose = truth @ pose_from_xyz_rpy(0.4, -0.5, 0.0, 0.0, 0.0, np.radians(8.0))
    guess_x = localizer.pose[0, 3]
    scan = scanner.scan(truth)
    estimate = localizer.update(scan.points, scan.timestamps, NO_MOTION)
    assert estimate.relocalized and estimate.status is Status.DEGENERATE, estimate.health
    assert estimate.pose[1, 3] == pytest.approx(0.3, abs=0.1)  # across: the fit
    assert abs(np.degrees(yaw_of(np.linalg.inv(truth) @ estimate.pose))) < 1.0
    assert estimate.pose[0, 3] == pytest.approx(guess_x, abs=0.02)  # along: odometry
    assert estimate.position_std > 0.0
    assert isinstance(estimate.ms, float) and estimate.ms > 0.0
