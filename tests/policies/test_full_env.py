"""The HLC's full simulation: the committed LLC drives, resets, collisions, moving boxes."""

import numpy as np
import pytest
import torch

from policies.hlc.training.full_env import FullSimConfig, FullSimEnv
from sim.robot import constants as rc
from sim.wfc_world import GeneratedWorld, from_text

OPEN = """
......
......
......
......
......
......
"""
# a wall tile at i = 3, j = 2..3 (rows are drawn with +y up): x in [6, 8], y in [4, 8]
WALL = """
......
......
...#..
...#..
......
......
"""


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    torch.set_num_threads(1)


@pytest.mark.parametrize("physics_dt", [rc.PHYSICS_DT, 0.005])
def test_the_llc_drives_forward_at_the_command_and_a_reset_puts_it_back(physics_dt):
    env = FullSimEnv(GeneratedWorld.from_tiles(from_text(OPEN)), 2,
                     FullSimConfig(physics_dt=physics_dt))
    # robot 0 along +x, robot 1 along +y standing still
    starts = np.array([[2.0, 6.0, 0.0], [6.0, 2.0, np.pi / 2]])
    env.reset(np.arange(2), starts)
    assert env.xy == pytest.approx(starts[:, :2]) and env.yaw == pytest.approx(starts[:, 2])
    for _ in range(20):  # 2 s
        env.step(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]))
        assert not env.fallen.any() and not env.collided.any()
    moved = env.xy - starts[:, :2]
    # 2 s at 1 m/s, less the LLC's start from rest: about 1.85 m (1.5-2.1), straight ahead
    assert 1.5 < moved[0, 0] < 2.1 and abs(moved[0, 1]) < 0.15
    assert np.linalg.norm(moved[1]) < 0.2
    assert env.base_velocity[0, 0] == pytest.approx(1.0, abs=0.15)
    # the LLC rewards tracking: its survival (1) and tracking terms dominate the penalties
    assert env.llc_reward.min() > 3.0
    hidden = env.llc_hidden
    assert hidden.shape == (2, 256) and hidden.dtype == np.float32
    assert np.abs(hidden).sum(axis=1).min() > 1.0

    env.reset(np.array([0]), starts[:1])
    assert env.xy[0] == pytest.approx(starts[0, :2]) and env.yaw[0] == pytest.approx(0.0)
    assert env.base_velocity[0] == pytest.approx(np.zeros(3), abs=1e-6)
    # the reset robot's LLC memory is cleared, the other robot's kept
    assert not env.llc_hidden[0].any() and env.llc_hidden[1] == pytest.approx(hidden[1])


def test_a_robot_driven_into_a_wall_is_collided_and_one_beside_it_is_not():
    env = FullSimEnv(GeneratedWorld.from_tiles(from_text(WALL)), 2)
    # robot 0 2 m before the wall's -x face (x = 6), robot 1 on the open row above it
    env.reset(np.arange(2), np.array([[4.0, 6.0, 0.0], [1.0, 10.0, 0.0]]))
    collided = np.zeros(2, bool)
    tracking_reward = []
    for _ in range(25):  # 2.5 s at 1 m/s: the front wheels meet the wall after ~1.5 s
        env.step(np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]))
        collided |= env.collided
        tracking_reward.append(env.llc_reward.copy())
    assert collided[0] and not collided[1]
    assert env.xy[0, 0] < 6.0  # it did not pass through
    # stopped by the wall, robot 0 loses the LLC's tracking reward that robot 1 keeps
    late = np.mean(tracking_reward[-8:], axis=0)
    assert late[0] < late[1] - 2.0


def test_moving_boxes_raise_their_robots_heights_only_and_come_closer():
    env = FullSimEnv(GeneratedWorld.from_tiles(from_text(OPEN)), 2,
                     FullSimConfig(max_boxes=3))
    # the first seed that gives robot 0 a box (a seed may draw none); robot 1 seed 0
    for seed in range(50):
        env.reset(np.arange(2), np.array([[6.0, 6.0, 0.0]] * 2), np.array([seed, 0]))
        if env.boxes.active[0].any():
            break
    k = int(np.flatnonzero(env.boxes.active[0])[0])
    centre = env.boxes.centers[0, k].copy()
    assert 3.0 <= np.linalg.norm(centre - [6.0, 6.0]) <= 8.0
    points = np.array([[centre], [centre]])
    heights = env.heights(points)[:, 0]
    assert heights[0] == pytest.approx(env.boxes.height[0, k])
    if not env.boxes.active[1].any():
        assert heights[1] == 0.0
    # in MuJoCo the box's top is at its height: the geom is sunk below the ground
    body = env.model.body(f"moving_box_{k}")
    mocap = env.batch.bind("mocap_pos")[0, body.mocapid[0]]
    assert mocap[:2] == pytest.approx(centre)
    geom_half = env.batch.expand("geom_size")[0, env.model.geom(f"moving_box_{k}_geom").id]
    assert mocap[2] + geom_half[2] == pytest.approx(env.boxes.height[0, k])
    before = np.linalg.norm(env.boxes.centers[0, k] - env.xy[0])
    env.step(np.zeros((2, 3)))
    after = np.linalg.norm(env.boxes.centers[0, k] - env.xy[0])
    # 0.1 s at its 0.1-0.5 m/s toward the robot (which stands)
    assert 0.005 < before - after < 0.06
