"""Distillation labels from a second teacher: the stairs teacher over the stairs tiles, the
told teacher elsewhere (policies/llc/training/labellers.py)."""

from types import SimpleNamespace

import numpy as np
import pytest
import torch
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout
from policies.llc.policy import LLCPolicy
from policies.llc.training.env import STAIRS_COLUMNS, LLCEnv
from policies.llc.training.labellers import (
    SplitTeacher,
    check_fits_teacher,
    install_second_teacher,
    over_tiles,
)
from policies.llc.training.recipe import LLCEnvConfig
from policies.llc.training.terrain import TYPES, Terrain

TOLD = CHECKPOINT_DIR / "llc_teacher_told.pt"
STAIRS_TEACHER = CHECKPOINT_DIR / "stairs_teacher.pt"


class Constant(torch.nn.Module):
    """A stand-in teacher: `value` for every robot, and the resets it was asked for."""

    def __init__(self, value: float):
        super().__init__()
        self.value, self.resets = value, []

    def forward(self, obs):
        return torch.full((obs.batch_size[0], 2), self.value)

    def reset(self, dones=None):
        self.resets.append(dones)


def test_a_split_teacher_labels_the_picked_robots_from_the_other_and_counts_them():
    own, other = Constant(1.0), Constant(-1.0)
    split = SplitTeacher(own, other, lambda obs: torch.tensor([True, False, False, True]))
    obs = TensorDict({}, batch_size=[4])
    assert split(obs)[:, 0].tolist() == [-1.0, 1.0, 1.0, -1.0]
    split(obs)
    assert split.take_other_share() == pytest.approx(0.5)
    assert split.take_other_share() == 0.0  # counted anew after each take
    dones = torch.tensor([True, False, False, False])
    split.reset(dones)
    assert own.resets == [dones] and other.resets == [dones]


def test_the_tile_under_a_map_point_by_hand():
    terrain = Terrain(heights=np.zeros((2, 2)), origin=np.array([-8.0, -8.0]))
    # 8 m tiles: column = type (flat 0-8 m, ..., stairs_up 48-56 m, stairs_down 56-64 m),
    # row = level (0-8 m ... 72-80 m); the border around them is -1
    points = np.array([[0.1, 0.1], [49.0, 3.0], [63.9, 79.9], [64.1, 3.0], [-0.1, 5.0],
                       [3.0, 80.1]])
    assert terrain.type_at(points).tolist() == [0, 6, 7, -1, -1, -1]


def _standing_robots(types: list[str], levels: list[int]) -> tuple[LLCEnv, TensorDict]:
    torch.set_num_threads(1)
    n = len(types)
    env = LLCEnv(LLCEnvConfig(num_envs=n, num_threads=1))
    env.evaluate(np.array([TYPES.index(t) for t in types]), np.array(levels),
                 np.zeros((n, 3)), seed=0)
    for _ in range(10):
        obs, *_ = env.step(torch.zeros(n, layout.NUM_ACTIONS))
    return env, obs


def test_labels_over_the_stairs_tiles_from_the_stairs_teacher_and_the_told_one_elsewhere():
    env, obs = _standing_robots(["stairs_up", "flat", "stairs_down", "step_up"], [0, 0, 9, 9])
    assert env.over_tile_types(STAIRS_COLUMNS).tolist() == [True, False, True, False]
    own, stairs = LLCPolicy(TOLD).model, LLCPolicy(STAIRS_TEACHER).model
    alg = SimpleNamespace(_raw_teacher=own, teacher=own)
    labels = install_second_teacher(alg, load_checkpoint(STAIRS_TEACHER,
                                                         layout.expected_signature),
                                    STAIRS_TEACHER, over_tiles(env, STAIRS_COLUMNS))
    assert alg.teacher is labels and labels.own is own  # the one Distillation saves
    with torch.no_grad():
        mixed, from_own, from_stairs = labels(obs), own(obs), stairs(obs)
    # the two teachers disagree on every robot, so the rows say whose label each is
    assert (from_own - from_stairs).abs().amax(dim=1).min() > 1e-3
    assert torch.equal(mixed[[0, 2]], from_stairs[[0, 2]])
    assert torch.equal(mixed[[1, 3]], from_own[[1, 3]])
    assert labels.take_other_share() == pytest.approx(0.5)


def test_a_second_teacher_of_another_layout_is_refused():
    teacher = load_checkpoint(TOLD, layout.expected_signature)
    other = {**teacher, "layout": layout.layout_signature(0.25)}  # another lateral lift
    with pytest.raises(CheckpointError, match="other.pt: its layout differs from the teacher's"):
        check_fits_teacher(other, teacher, "other.pt")
    check_fits_teacher(load_checkpoint(STAIRS_TEACHER, layout.expected_signature), teacher,
                       STAIRS_TEACHER)
