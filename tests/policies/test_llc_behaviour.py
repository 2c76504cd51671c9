"""Behaviour of the committed student LLC in the flat site (a real rollout, 400 Hz physics)."""

import numpy as np
import pytest
import torch

from policies.checkpoints import CHECKPOINT_DIR
from policies.llc.drive import LLCRunner, drive
from policies.llc.policy import LLCPolicy
from sim.site import load_site
from sim.world import World

pytestmark = pytest.mark.skipif(not (CHECKPOINT_DIR / "llc_student.pt").is_file(),
                                reason="no committed student checkpoint")


@pytest.fixture(scope="module")
def flat(repo_maps_module):
    torch.set_num_threads(1)
    return load_site("flat", repo_maps_module)


@pytest.fixture(scope="module")
def repo_maps_module():
    from pathlib import Path
    return Path(__file__).resolve().parents[2] / "maps"


def test_student_drives_forward_at_one_metre_per_second(flat):
    result = drive(flat, (1.0, 0.0, 0.0), seconds=5.0, controller="llc")
    assert result["falls"] == 0
    assert result["distance_m"] >= 4.0


def _hold(flat, command, seconds: float = 3.0) -> tuple[float, float]:
    """Turned angle (rad) and sideways travel in the starting heading's frame (m) of the
    student holding a command in the flat twin; fails on a fall."""
    world = World(flat, lidars=(), with_people=False)
    runner = LLCRunner(world, LLCPolicy.load("llc"))
    base = runner.rl.index.base_qpos_adr
    start = world.data.qpos[base:base + 2].copy()
    yaw = []
    for _ in range(round(seconds / 0.02)):
        _, state = runner.step(np.asarray(command, float))
        assert not state["fallen"][0]
        yaw.append(state["yaw"][0])
    dx, dy = world.data.qpos[base:base + 2] - start
    return float(np.sum(np.diff(np.unwrap(yaw)))), float(-np.sin(yaw[0]) * dx
                                                          + np.cos(yaw[0]) * dy)


@pytest.mark.parametrize("omega", [1.0, -1.0])
def test_student_turns_the_commanded_way(flat, omega):
    turned, _ = _hold(flat, (0.0, 0.0, omega))
    # At least 2.5 rad in 3 s (3 rad would be perfect tracking). On the turning trot the
    # students turn 2.90 / -2.90 rad; those that rolled to turn managed 0.67-2.08 rad.
    assert np.sign(turned) == np.sign(omega)
    assert abs(turned) > 2.5


@pytest.mark.parametrize("v_y", [0.6, -0.6])
def test_student_steps_sideways_the_commanded_way(flat, v_y):
    # The wheels cannot roll sideways: this is the lateral trot (docs/llc.md). A student on
    # the turning trot covered 0.88 / -0.93 m in 3 s (1.8 m would be perfect tracking).
    turned, sideways = _hold(flat, (0.0, v_y, 0.0))
    assert np.sign(sideways) == np.sign(v_y)
    assert abs(sideways) > 0.7
    assert abs(turned) < 0.5
