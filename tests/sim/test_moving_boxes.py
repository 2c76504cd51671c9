"""Moving boxes: motion toward each robot, height tops, spawning, MuJoCo mocap bodies."""

import mujoco
import numpy as np
import pytest

from sim.moving_boxes import (
    GEOM_HALF_HEIGHT,
    MOVING_BOX_NAMES,
    PARKING_Z,
    MovingBoxes,
    add_moving_boxes,
    mocap_positions,
    open_ground_clearance,
)
from sim.robot import constants as rc
from sim.robot import robot_xml_path
from sim.wfc_world import FLOOR0, GeneratedWorld, from_text
from sim.world import quiet_attach


def _boxes(centers, half, height, speed, active) -> MovingBoxes:
    return MovingBoxes(centers=np.array(centers, float), half_size=np.array(half, float),
                       height=np.array(height, float), speed=np.array(speed, float),
                       active=np.array(active, bool))


def test_boxes_move_toward_their_own_robot_at_their_speed():
    # robot 0 at the origin, box 3-4-5 m away at 0.5 m/s; robot 1 at (10, 0), box at 0.2 m/s
    boxes = _boxes([[[3, 4], [9, 9]], [[10, 2], [0, 0]]], [[0.3, 0.3], [0.3, 0.3]],
                   [[0.7, 0.7], [0.7, 0.7]], [[0.5, 0.5], [0.2, 0.5]],
                   [[True, False], [True, False]])
    robots = np.array([[0.0, 0.0], [10.0, 0.0]])
    for _ in range(10):
        boxes.advance(robots, 0.1)
    # 1 s: 0.5 m along (-0.6, -0.8) from (3, 4); 0.2 m along -y from (10, 2)
    np.testing.assert_allclose(boxes.centers[0, 0], [2.7, 3.6])
    np.testing.assert_allclose(boxes.centers[1, 0], [10.0, 1.8])
    np.testing.assert_allclose(boxes.centers[:, 1], [[9, 9], [0, 0]])  # inactive: stay


def test_a_box_stops_on_its_robot_instead_of_passing_it():
    boxes = _boxes([[[0.1, 0.0]]], [[0.3]], [[0.7]], [[0.5]], [[True]])
    boxes.advance(np.zeros((1, 2)), 1.0)
    np.testing.assert_allclose(boxes.centers[0, 0], [0.0, 0.0])


def test_tops_hand_cases():
    # robot 0: box at (1, 1) 1 m wide, 0.7 m high, and an overlapping 0.9 m box at (1.5, 1);
    # robot 1: one inactive box at its points
    boxes = _boxes([[[1, 1], [1.5, 1]], [[1, 1], [0, 0]]], [[0.5, 0.2], [0.5, 0.5]],
                   [[0.7, 0.9], [0.8, 0.8]], [[0.1, 0.1], [0.1, 0.1]],
                   [[True, True], [False, False]])
    points = np.array([[[1.2, 0.6], [1.6, 1.0], [1.45, 1.1], [2.0, 2.0]]] * 2)
    np.testing.assert_allclose(boxes.tops(points), [[0.7, 0.9, 0.9, 0.0], [0, 0, 0, 0]])


def test_boxes_stop_at_a_wall_and_slide_along_it():
    # a wall tile at x in [4, 6] (tiles (2, 0..2)); robot right of it, box left of it
    world = GeneratedWorld.from_tiles(from_text("..#..\n..#..\n..#..\n.....\n....."))
    boxes = MovingBoxes.empty(1, 1)
    boxes.clearance, boxes.origin = open_ground_clearance(world.heights), world.origin
    boxes.centers[0, 0], boxes.half_size[0, 0] = [2.0, 7.0], 0.3
    boxes.height[0, 0], boxes.speed[0, 0], boxes.active[0, 0] = 0.7, 0.5, True
    robot = np.array([[9.0, 9.0]])
    for _ in range(100):  # 10 s, 5 m of travel if nothing stopped it
        boxes.advance(robot, 0.1)
    x, y = boxes.centers[0, 0]
    assert x + 0.3 <= 4.0 + 0.05  # pressed against the wall, not into it
    assert y > 9.0 - 0.1  # slid along it (up to the robot's y, the border beyond)


def test_sampled_boxes_start_3_to_8_m_away_on_open_ground():
    world = GeneratedWorld.generate(3)
    rng = np.random.default_rng(0)
    robots = world.node_xy(sorted(world.graph.nodes)[:16])
    counts = []
    for _ in range(5):
        boxes = MovingBoxes.sample(rng, world, robots, max_boxes=4)
        assert boxes.centers.shape == (16, 4, 2)
        counts += list(boxes.active.sum(axis=1))
        d = np.linalg.norm(boxes.centers - robots[:, None], axis=-1)[boxes.active]
        assert ((d >= 3.0) & (d <= 8.0)).all()  # so never inside the robot's 1.5 m
        c, h = boxes.centers[boxes.active], boxes.half_size[boxes.active]
        assert (world.tile_at(c) == FLOOR0).all()
        for x0, x1, y0, y1, _ in world.boxes:  # no static box under a footprint
            apart = (c[:, 0] + h <= x0) | (c[:, 0] - h >= x1) | (c[:, 1] + h <= y0) | \
                (c[:, 1] - h >= y1)
            assert apart.all()
        for key, (lo, hi) in (("speed", (0.1, 0.5)), ("height", (0.5, 1.0)),
                              ("half_size", (0.2, 0.4))):
            v = getattr(boxes, key)[boxes.active]
            assert ((v >= lo) & (v <= hi)).all()
    assert min(counts) == 0 and max(counts) == 4  # a random number of boxes per robot


def test_mocap_boxes_collide_with_the_robot_only():
    world = GeneratedWorld.from_tiles(from_text("...\n.#.\n..."))
    spec = mujoco.MjSpec()
    world.add_to_spec(spec)
    add_moving_boxes(spec, 3)
    robot = mujoco.MjSpec.from_file(robot_xml_path())
    for key in list(robot.keys):
        robot.delete(key)
    with quiet_attach():
        spec.worldbody.add_frame().attach_body(robot.body(rc.BASE_BODY), "", "")
        model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[:3] = [1.0, 1.0, 0.6]  # the robot's free joint: standing over tile (0, 0)
    boxes = _boxes([[[1.0, 1.0], [3.0, 3.0], [0, 0]]], [[0.4, 0.4, 0.4]], [[0.7, 0.7, 0.7]],
                   [[0.1] * 3], [[True, True, False]])  # on the robot; in the wall; parked
    pos = mocap_positions(boxes)
    np.testing.assert_allclose(pos[0, 0], [1.0, 1.0, 0.7 - GEOM_HALF_HEIGHT])
    assert pos[0, 2, 2] == PARKING_Z
    data.mocap_pos[:] = pos[0]
    mujoco.mj_forward(model, data)
    geoms = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{n}_geom")
             for n in MOVING_BOX_NAMES[:3]]
    touching = {int(g) for c in data.contact[:data.ncon] for g in (c.geom1, c.geom2)}
    assert geoms[0] in touching  # the box on the robot pushes it
    assert geoms[1] not in touching and geoms[2] not in touching  # no contacts with walls
    robot_body = model.body(rc.BASE_BODY).id
    others = [model.geom_bodyid[g] for c in data.contact[:data.ncon]
              for g in (c.geom1, c.geom2) if geoms[0] in (c.geom1, c.geom2) and g != geoms[0]]
    assert others and all(model.body_rootid[b] == robot_body for b in others)


@pytest.mark.parametrize("k", [9])
def test_more_boxes_than_names_are_refused(k):
    with pytest.raises(ValueError):
        add_moving_boxes(mujoco.MjSpec(), k)
