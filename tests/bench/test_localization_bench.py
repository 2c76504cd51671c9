"""The bench's own geometry helpers (the full bench is a `citynav bench` command, not a test)."""

import mujoco
import numpy as np
import pytest

from app.autonomy.elevation_map import ElevationMap
from bench.localization import (
    BenchConfig,
    _elevation_errors,
    scripted_trajectory,
    true_terrain,
)
from sim.pedestrians import Pedestrians
from sim.robot import constants as rc
from sim.site import PedestrianRoute

SCENE = """<mujoco><worldbody>
  <geom type="box" pos="0 0 -0.1" size="30 30 0.1"/>
  <geom type="box" pos="10 0 0.075" size="5 3 0.075"/>
  <geom type="box" pos="10 0 4.2" size="5 3 0.2"/>
  <geom type="box" pos="-10 0 5" size="2 2 5"/>
</worldbody></mujoco>"""  # ground, a 15 cm platform under a roof at 4-4.4 m, a tall building


@pytest.fixture(scope="module")
def scene():
    model = mujoco.MjModel.from_xml_string(SCENE)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def test_true_terrain_under_roofs_and_inside_buildings(scene):
    model, data = scene
    xy = np.array([[0.0, 5.0], [10.0, 0.0], [-10.0, 0.0], [-12.5, 0.0]])
    heights = true_terrain(model, data, xy, ceiling=1.8)
    np.testing.assert_allclose(heights[[0, 1, 3]], [0.0, 0.15, 0.0], atol=1e-9)
    assert np.isnan(heights[2])  # inside the building: not terrain the map can hold


def test_scripted_route_passes_under_the_roof(scene):
    model, data = scene
    traj = scripted_trajectory(model, data, [(0.0, 0.0), (20.0, 0.0)], BenchConfig(speed=2.0))
    speed = np.linalg.norm(np.diff(traj.position[:, :2], axis=0), axis=1) / rc.PHYSICS_DT
    np.testing.assert_allclose(speed, 2.0, rtol=1e-6)
    under = np.abs(traj.position[:, 0] - 10.0) < 3.0
    np.testing.assert_allclose(traj.position[under, 2], 0.15 + rc.STANDING_BASE_HEIGHT,
                               atol=0.01)  # on the platform, not on the roof
    assert traj.position[-1, 0] == pytest.approx(20.0, abs=0.1)


def test_elevation_scoring_skips_cells_measured_with_a_person_on_them(scene):
    """A cell mapped at t = 0 while a person stood on it (then hidden) holds the person, not
    terrain; cells within two cells of a step are not scored; the rest are, against truth."""
    model, data = scene
    emap = ElevationMap()
    base = np.array([0.0, 0.0, 0.56])
    pose = np.eye(4)
    pose[:3, 3] = base
    walker = Pedestrians((PedestrianRoute("walker", ((1.0, 1.0), (31.0, 1.0)), 1.0, False),))
    emap.update(np.array([[1.02, 1.02, 1.5], [-1.02, -1.02, 0.01]]), base, base, stamp=0.0)
    # at t = 5 s the walker is 5 m on: only the time of the measurement keeps its cell out
    errors, every = _elevation_errors(model, data, emap, pose, walker, t=5.0, margin=2)
    assert errors == pytest.approx([0.01]) and every == pytest.approx([0.01])
    # a cell 5 cm from the platform's edge (x = 5 m) is an edge cell: scored only in `every`
    emap.update(np.array([[4.93, 0.02, 0.3]]), base, base + [2.0, 0.0, 0.0], stamp=6.0)
    errors, every = _elevation_errors(model, data, emap, pose, walker, t=6.0, margin=2)
    assert errors == pytest.approx([0.01]) and sorted(every) == pytest.approx([0.01, 0.3])
