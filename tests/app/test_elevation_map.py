import numpy as np
import pytest
from perception_scenes import GROUND, Scanner

from app.autonomy.elevation_map import ElevationMap, ElevationMapConfig
from app.autonomy.localization import pose_from_xyz_rpy, transform
from policies.observations import HLC_SCAN_SHAPE, hlc_base_scan_offsets
from sim.sensors import DOME, LidarSpec

BOX = ((1.6, -0.7, 0.15), (0.25, 0.25, 0.15))  # 0.3 m tall, 0.5 m square
STEP = ((3.5, 0.5, 0.075), (1.0, 1.5, 0.075))  # a 0.15 m step up, from x = 2.5 m
# The dome LiDARs where the robot carries them (sim/robot/robot.xml), base 0.56 m up
DOMES = {"front": ((0.39, 0.0, 0.02), (0.0, 2.0944, 0.0)),
         "rear": ((-0.39, 0.0, 0.02), (0.0, -2.0944, 0.0))}


def truth(x, y):
    in_box = (np.abs(x - BOX[0][0]) <= 0.25) & (np.abs(y - BOX[0][1]) <= 0.25)
    on_step = (np.abs(x - STEP[0][0]) <= 1.0) & (np.abs(y - STEP[0][1]) <= 1.5)
    return np.where(in_box, 0.3, np.where(on_step, 0.15, 0.0))


@pytest.fixture(scope="module")
def mapped():
    scanner = Scanner([GROUND, BOX, STEP], sites=DOMES, seed=4)
    emap = ElevationMap()
    for k, x in enumerate((-0.6, -0.3, 0.0, 0.3)):
        base = pose_from_xyz_rpy(x, 0.0, 0.56)
        scanner.place(base)
        for name in DOMES:
            spec = LidarSpec(**{**DOME.__dict__, "site": name})
            scan = scanner.scan(base, spec)
            site = scanner.model.site(name).id
            pose = np.eye(4)
            pose[:3, :3] = scanner.data.site_xmat[site].reshape(3, 3)
            pose[:3, 3] = scanner.data.site_xpos[site]
            emap.update(transform(scan.points, pose), pose[:3, 3], base[:3, 3], stamp=0.1 * k)
    return emap


def interior_errors(emap, region):
    (cx, cy, _), (hx, hy, _) = region
    centres = emap.cell_centers()
    x, y = centres[..., 0], centres[..., 1]
    inside = (np.abs(x - cx) < hx - 0.06) & (np.abs(y - cy) < hy - 0.06)
    inside &= np.isfinite(emap.height)
    return emap.height[inside] - truth(x[inside], y[inside])


def test_box_and_step_within_3cm(mapped):
    box = interior_errors(mapped, BOX)
    step = interior_errors(mapped, ((3.0, 0.5, 0.0), (0.5, 1.5, 0.0)))  # its near half
    ground = interior_errors(mapped, ((0.0, 1.5, 0.0), (1.0, 1.0, 0.0)))
    for errors in (box, step, ground):
        assert len(errors) > 50
        assert np.percentile(np.abs(errors), 99) < 0.03
        assert np.sqrt(np.mean(errors ** 2)) < 0.015 and abs(np.mean(errors)) < 0.01


def test_cells_carry_variance_and_time(mapped):
    seen = np.isfinite(mapped.height)
    assert np.all(np.isfinite(mapped.variance[seen])) and np.all(mapped.variance[seen] > 0)
    assert np.nanmax(mapped.stamp) == pytest.approx(0.3)
    assert np.all(np.isnan(mapped.stamp[~seen]))


def test_kalman_fusion_by_hand():
    cfg = ElevationMapConfig(range_noise=0.1, range_noise_per_m=0.0, pose_variance=0.0,
                             process_noise=0.0, outlier_gate=10.0)
    emap = ElevationMap(cfg)
    origin = np.zeros(3)
    emap.update(np.array([[0.52, 0.52, 0.10]]), origin, origin, stamp=0.0)
    emap.update(np.array([[0.52, 0.52, 0.20], [0.53, 0.53, 0.20]]), origin, origin, stamp=0.1)
    # variances 0.01 (one point) and 0.005 (two): h = (0.1 / 0.01 + 0.2 / 0.005) / 300
    assert emap.sample(np.array([0.52, 0.52])) == pytest.approx(0.5 / 3)
    i, j = np.floor((np.array([0.52, 0.52]) - emap.origin) / cfg.resolution).astype(int)
    assert emap.variance[i, j] == pytest.approx(0.01 * 0.005 / 0.015)


def test_disagreement_replaces_the_cell_and_ceilings_are_ignored():
    emap = ElevationMap()
    base = np.array([0.0, 0.0, 0.56])
    emap.update(np.array([[1.0, 1.0, 0.8]]), base, base, stamp=0.0)  # someone stood here
    emap.update(np.array([[1.0, 1.0, 0.0], [1.0, 1.0, 0.01]]), base, base, stamp=0.1)
    assert emap.sample(np.array([1.0, 1.0])) == pytest.approx(0.005)
    emap.update(np.array([[-1.0, 1.0, 3.0]]), base, base, stamp=0.2)  # an arcade's roof
    assert np.isnan(emap.sample(np.array([-1.0, 1.0])))


def test_shifting_keeps_the_world_fixed():
    emap = ElevationMap()
    base = np.array([0.0, 0.0, 0.56])
    emap.update(np.array([[1.02, -0.51, 0.25]]), base, base, stamp=0.0)
    emap.move_to(2.5, 1.0)  # 50 and 20 cells: the point is still in the map
    assert emap.sample(np.array([1.02, -0.51])) == pytest.approx(0.25)
    assert np.isfinite(emap.height).sum() == 1
    emap.move_to(20.0, 0.0)  # it left the map
    assert np.isnan(emap.sample(np.array([1.02, -0.51])))
    assert not np.isfinite(emap.height).any()


def test_sampling_the_hlc_layout(mapped):
    grid = mapped.sample_layout(hlc_base_scan_offsets(), 0.0, 0.0, 0.0).reshape(HLC_SCAN_SHAPE)
    # the step covers the front rows from x = 2.5 m to 3.0 m (rows 27 to 30) at y >= -1;
    # row 27 (x = 2.55 m) lies on the cell of its edge. Unseen cells read NaN.
    step, ground = grid[28:, 4:], grid[10:20, 8:13]
    assert np.isfinite(step).sum() > 10 and np.isfinite(ground).sum() > 10
    np.testing.assert_allclose(step[np.isfinite(step)], 0.15, atol=0.03)
    np.testing.assert_allclose(ground[np.isfinite(ground)], 0.0, atol=0.03)
    filled = mapped.sample_layout(hlc_base_scan_offsets(), 0.0, 0.0, 0.0, fill=-1.0)
    assert np.all(filled[~np.isfinite(grid.ravel())] == -1.0)
    assert mapped.update_ms < 50.0


def test_a_sweep_taken_while_moving_is_deskewed():
    """A sensor moving 1 m along x during its sweep: the sweep lands where the wall is."""
    emap = ElevationMap()
    # A wall top at x = 2 m, seen at t = 0 (0.0 s into the sweep) and t = 1 (its end); in the
    # sensor frame the same point reads 1 m closer at the end of the sweep
    points = np.array([[2.0, 0.0, -0.3], [1.0, 0.1, -0.3]])
    times = np.array([0.0, 0.1])
    motion = pose_from_xyz_rpy(1.0, 0.0, 0.0)  # the sensor's motion over the sweep
    end_pose = pose_from_xyz_rpy(1.0, 0.0, 0.56)  # map <- sensor at the end of the sweep
    emap.update_scan(points, times, end_pose, motion, end_pose[:3, 3], stamp=0.1)
    # both readings land on x = 2 m (deskewed into the sensor frame at the sweep's end)
    assert emap.sample(np.array([[2.0, 0.0], [2.0, 0.1]])) == pytest.approx([0.26, 0.26])


def test_points_a_wall_spills_into_a_ground_cell_do_not_raise_it():
    # One 5 cm cell: twelve ground returns, and two of a wall face beside it that range
    # noise put inside the cell (at 0.7 and 1.1 m: neither has two others within 8 cm).
    emap = ElevationMap(ElevationMapConfig(range_noise_per_m=0.0))
    base = np.array([0.0, 0.0, 0.56])
    rng = np.random.default_rng(0)
    ground = np.column_stack([np.full(12, 1.02), np.full(12, 1.02), rng.normal(0, 0.003, 12)])
    spill = np.array([[1.03, 1.01, 0.7], [1.01, 1.03, 1.1]])
    emap.update(np.vstack([ground, spill]), base, base, stamp=0.0)
    assert emap.sample(np.array([1.02, 1.02])) == pytest.approx(0.0, abs=0.005)
    # the top of a real box is many returns: it is the cell's height
    top = np.column_stack([np.full(5, -1.02), np.full(5, 1.02), np.full(5, 0.3)])
    emap.update(np.vstack([top, [[-1.02, 1.02, 0.0]]]), base, base, stamp=0.1)
    assert emap.sample(np.array([-1.02, 1.02])) == pytest.approx(0.3)
