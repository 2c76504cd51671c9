"""Sensors against known geometry: a wall and a box at known distances, gravity, a spin."""

import mujoco
import numpy as np
import pytest

from sim.robot import constants as rc
from sim.sensors import VLP16, Imu, LidarSpec, RotatingLidar, cast_full_scan
from sim.site import load_site
from sim.world import World
from tests.conftest import write_site

WALL_X = 6.0  # the wall's face, map frame
BOX_Y = 4.0  # the box's face toward the robot
WORLD = (f'<geom name="wall" type="box" size="0.2 15 3" pos="{WALL_X + 0.2} 0 3"/>'
         f'<geom name="crate" type="box" size="1 0.5 1" pos="0 {BOX_Y + 0.5} 1"/>')


@pytest.fixture
def world(maps_dir):
    write_site(maps_dir, "room", WORLD)
    return World(load_site("room", maps_dir), lidars=(VLP16,), with_people=False)


def _hits(scan, model, geom):
    return scan.geom_ids == model.geom(geom).id


def test_lidar_ranges_to_wall_and_box_within_noise(world):
    scan = cast_full_scan(VLP16, world.model, world.data, np.random.default_rng(1))
    sensor = world.data.site_xpos[world.model.site(rc.TOP_LIDAR_SITE).id]
    rot = world.data.site_xmat[world.model.site(rc.TOP_LIDAR_SITE).id].reshape(3, 3)
    world_points = sensor + scan.points @ rot.T
    wall = _hits(scan, world.model, "wall")
    crate = _hits(scan, world.model, "crate")
    assert wall.sum() > 100 and crate.sum() > 20
    # Every wall return lies on the plane x = WALL_X, every crate return on y = BOX_Y,
    # within 4 sigma of the 2 cm range noise.
    assert np.abs(world_points[wall, 0] - WALL_X).max() < 4 * VLP16.range_noise_std
    assert np.abs(world_points[crate, 1] - BOX_Y).max() < 4 * VLP16.range_noise_std
    # The straight-ahead column: range = distance to the wall / cos(elevation).
    ahead = wall & (np.abs(scan.points[:, 1]) < 1e-9)
    ranges = np.linalg.norm(scan.points[ahead], axis=1)
    elev = np.radians(np.array(VLP16.elevations_deg))[scan.ring[ahead]]
    expected = (WALL_X - sensor[0]) / np.cos(elev)
    assert np.abs(ranges - expected).max() < 4 * VLP16.range_noise_std
    assert abs(np.mean(ranges - expected)) < 0.01


def test_lidar_never_sees_the_robot(world):
    robot_geoms = {i for i in range(world.model.ngeom)
                   if world.model.geom_bodyid[i] != 0 and world.model.geom_group[i] in (1, 2)}
    for spec in (VLP16, LidarSpec("down", rc.FRONT_DOME_SITE, (0.0, 30.0, 60.0, 88.0), 90,
                                  max_range=30.0)):
        scan = cast_full_scan(spec, world.model, world.data)
        assert not robot_geoms & set(scan.geom_ids.tolist())
        assert np.linalg.norm(scan.points, axis=1).min() > 0.3  # nothing inside the robot


def test_sweep_timestamps_and_motion_distortion(world):
    """A sensor moving at 2 m/s toward the wall sees it 20 cm nearer at the end of the sweep."""
    model, data = world.model, world.data
    spec = LidarSpec("slow", rc.TOP_LIDAR_SITE, (0.0,), 360, range_noise_std=0.0)
    lidar = RotatingLidar(spec, model)
    a = world.index.base_qpos_adr
    scan = None
    for k in range(int(0.1 / rc.PHYSICS_DT) + 2):
        data.time = k * rc.PHYSICS_DT
        data.qpos[a] = -1.0 + 2.0 * data.time  # scripted motion along +x
        mujoco.mj_kinematics(model, data)
        scan = lidar.update(model, data) or scan
    assert scan is not None and scan.timestamps.min() == 0.0
    assert scan.timestamps.max() == pytest.approx(0.1 * 359 / 360)
    # The ray fired toward +x (column 0, t=0) and the ray fired just before the sweep ends
    # toward ~+x (column 359, t~0.1 s) differ by the 0.2 m the sensor moved.
    first = scan.points[0, 0]
    last = np.linalg.norm(scan.points[-1])
    assert first - last == pytest.approx(0.2 * 359 / 360, abs=0.01)


def test_imu_reads_gravity_at_rest(world):
    world.step(400)  # settle 1 s
    imu = Imu(world.model, seed=3)
    samples = np.array([np.concatenate(imu.read(world.data, rc.PHYSICS_DT))
                        for _ in range(400)])
    accel, gyro = samples[:, :3].mean(0), samples[:, 3:].mean(0)
    assert accel == pytest.approx([0.0, 0.0, 9.81], abs=0.05)
    assert np.abs(gyro).max() < 0.01


def test_imu_reads_the_rate_of_a_scripted_spin(world):
    model, data = world.model, world.data
    mujoco.mj_resetData(model, data)
    a, d = world.index.base_qpos_adr, world.index.base_dof_adr
    data.qpos[a:a + 3] = (0, 0, 3.0)  # in the air
    model.opt.gravity[:] = 0.0
    data.qvel[d + 3:d + 6] = (0.0, 0.0, 1.5)  # yaw rate 1.5 rad/s, body frame
    mujoco.mj_forward(model, data)
    gyro = Imu(model, seed=0).read(data, rc.PHYSICS_DT)[1]
    assert gyro == pytest.approx([0.0, 0.0, 1.5], abs=0.03)
