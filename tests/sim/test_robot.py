"""The robot model: mass, standing with the default PD targets, driving on its wheels."""

import numpy as np
import pytest

from sim.robot import constants as rc
from sim.sensors import ground_truth_pose, wheel_contacts
from sim.site import load_site
from sim.world import World


@pytest.fixture(scope="module")
def flat_world(repo_maps_module):
    return World(load_site("flat", repo_maps_module), lidars=(), with_people=False)


@pytest.fixture(scope="module")
def repo_maps_module():
    from pathlib import Path
    return Path(__file__).resolve().parents[2] / "maps"


def test_mass_and_joint_layout(flat_world):
    assert 50.0 <= flat_world.index.mass <= 60.0
    m = flat_world.model
    for name in rc.LEG_JOINTS:
        lo, hi = m.joint(name).range
        assert -np.pi < lo < hi < np.pi  # radians, not degrees
    assert m.opt.timestep == pytest.approx(0.0025)
    assert m.geom(rc.WHEEL_GEOMS[0]).size[0] == pytest.approx(rc.WHEEL_RADIUS)


def test_stands_ten_seconds_at_default_targets(flat_world):
    flat_world.reset()
    start, _ = ground_truth_pose(flat_world.data, flat_world.index)
    flat_world.step(int(10.0 / rc.PHYSICS_DT))
    end, quat = ground_truth_pose(flat_world.data, flat_world.index)
    assert 0.5 <= end[2] <= 0.6
    assert np.linalg.norm(end[:2] - start[:2]) < 0.05
    assert abs(quat[0]) > 0.999  # still level
    assert wheel_contacts(flat_world.data, flat_world.index).all()


def test_drives_straight_on_constant_wheel_velocity(flat_world):
    flat_world.reset()
    flat_world.step(200)  # settle
    start, _ = ground_truth_pose(flat_world.data, flat_world.index)
    wheel_speed = 5.0  # rad/s -> 0.7 m/s
    flat_world.set_targets(rc.DEFAULT_LEG_POSITIONS, np.full(4, wheel_speed))
    seconds = 5.0
    flat_world.step(int(seconds / rc.PHYSICS_DT))
    end, quat = ground_truth_pose(flat_world.data, flat_world.index)
    travelled = end[:2] - start[:2]
    expected = wheel_speed * rc.WHEEL_RADIUS * seconds  # 3.5 m, minus the spin-up
    assert expected * 0.9 < travelled[0] < expected * 1.02
    assert abs(travelled[1]) < 0.05
    yaw = 2 * np.arctan2(quat[3], quat[0])
    assert abs(yaw) < np.radians(2.0)
