import mujoco
import numpy as np
import pytest

from sim.pedestrians import PERSON_HEIGHT, Pedestrians, detect_people
from sim.sensors import VLP16, cast_full_scan
from sim.site import PedestrianRoute, load_site
from sim.world import World
from tests.conftest import write_site

ROUTES = """
[[pedestrians]]
name = "walker"
speed = 1.0
loop = false
waypoints = [[5.0, 0.0], [5.0, 10.0]]

[[pedestrians]]
name = "behind"
speed = 0.5
waypoints = [[-6.0, 0.0], [-6.0, 1.0], [-7.0, 1.0]]
"""


def test_walks_its_route_at_its_speed_and_back():
    peds = Pedestrians((PedestrianRoute("a", ((0.0, 0.0), (10.0, 0.0)), 1.5, loop=False),))
    assert peds.positions(2.0)[0] == pytest.approx([3.0, 0.0])
    assert peds.positions(10.0)[0] == pytest.approx([5.0, 0.0])  # 15 m: 10 there, 5 back
    loop = Pedestrians((PedestrianRoute("b", ((0, 0), (4, 0), (4, 3)), 1.0, loop=True),))
    assert loop.positions(6.0)[0] == pytest.approx([4.0, 2.0])
    assert loop.positions(10.0)[0] == pytest.approx([1.6, 1.2])  # on the closing leg
    assert loop.positions(12.0)[0] == pytest.approx([0.0, 0.0])  # perimeter 12 m


@pytest.fixture
def world(maps_dir):
    wall = '<geom name="wall" type="box" size="0.1 2 2" pos="3 -4 2"/>'
    write_site(maps_dir, "street", wall, ROUTES)
    return World(load_site("street", maps_dir), lidars=())


def test_people_stand_on_the_ground_and_the_lidar_sees_them(world):
    person = world.model.body("person_0").mocapid[0]
    assert world.data.mocap_pos[person] == pytest.approx([5.0, 0.0, PERSON_HEIGHT / 2])
    scan = cast_full_scan(VLP16, world.model, world.data)
    seen = {world.model.geom(int(g)).name for g in set(scan.geom_ids.tolist())}
    assert "person_0_geom" in seen


def test_detector_reports_people_in_view_in_the_base_frame(world):
    rng = np.random.default_rng(0)
    people = world.pedestrians.positions(world.data.time)  # (5, 0) ahead, (-6, 0) behind
    detections = np.array([detect_people(world.model, world.data, people, rng)
                           for _ in range(40)], dtype=object)
    hits = [d for d in detections if len(d)]
    assert len(hits) >= 30  # 5 % misses
    mean = np.mean([d[0] for d in hits], axis=0)
    assert mean[:2] == pytest.approx([5.0, 0.0], abs=0.1)  # robot at the origin, yaw 0
    assert all(len(d) <= 1 for d in detections)  # the person behind is never reported


def test_detector_respects_occlusion_and_range(world):
    rng = np.random.default_rng(0)
    mujoco.mj_forward(world.model, world.data)
    hidden = np.array([[10.0, -9.0]])  # in view, 13 m away, but behind the wall at x=3
    mirrored = np.array([[10.0, 9.0]])  # the same, with a free line of sight
    far = np.array([[25.0, 0.0]])
    assert len(detect_people(world.model, world.data, hidden, rng)) == 0
    assert len(detect_people(world.model, world.data, mirrored, rng)) == 1
    assert len(detect_people(world.model, world.data, far, rng)) == 0
