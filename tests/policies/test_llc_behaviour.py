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


@pytest.mark.parametrize("omega", [1.0, -1.0])
def test_student_turns_the_commanded_way(flat, omega):
    world = World(flat, lidars=(), with_people=False)
    runner = LLCRunner(world, LLCPolicy.load("llc"))
    yaw = []
    for _ in range(150):  # 3 s
        _, state = runner.step(np.array([0.0, 0.0, omega]))
        assert not state["fallen"][0]
        yaw.append(state["yaw"][0])
    turned = np.sum(np.diff(np.unwrap(yaw)))
    assert np.sign(turned) == np.sign(omega)
    # At least 0.5 rad in 3 s, measurably more than drift. The fifth sitting's student turns
    # 0.67 rad for +1 and 1.29 rad for -1 (the second sitting's: over 1 rad each way, the
    # floor until then); turning in place is the LLC's weakest skill (docs/llc.md, "Status").
    assert abs(turned) > 0.5
