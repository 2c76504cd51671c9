"""Distillation labels from two teachers: the flat-ground one where the wheel rings read flat,
the stairs one over the stairs tiles, the steps one at the step tiles' edges."""

import json
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout
from policies.llc.config import LLCEnvConfig
from policies.llc.env import STAIRS_COLUMNS, LLCEnv
from policies.llc.policy import LLCPolicy
from policies.llc.terrain import TYPES, Terrain
from policies.llc.train import (
    StudentTrainConfig,
    train_student,
    training_state_path,
    with_overrides,
)
from policies.llc.two_teachers import (
    check_fits_teacher,
    flat_ground,
    install_second_teacher,
    on_flat_ground,
    over_edges_of_tiles,
    over_tiles,
)
from policies.llc.widen import term_slices

TEACHER = CHECKPOINT_DIR / "llc_teacher.pt"
FLAT_TEACHER = CHECKPOINT_DIR / "candidates" / "thirtieth" / "llc_teacher.pt"
STAIRS_TEACHER = CHECKPOINT_DIR / "candidates" / "forty-fifth" / "llc_teacher.pt"
STEPS_TEACHER = CHECKPOINT_DIR / "candidates" / "forty-eighth" / "llc_teacher.pt"  # any fits
HEIGHTS = term_slices(layout.group_terms("teacher"))["heights"]


def test_flat_ground_by_hand():
    obs = torch.zeros(4, layout.TEACHER_OBS_DIM)
    obs[:, HEIGHTS] = 0.1  # the base 0.1 m over its nominal height: still a plane
    obs[1, HEIGHTS.start + 17] = 0.15  # one sample 5 cm lower: a step in a ring
    obs[2, HEIGHTS.start + 3] = 0.085  # 1.5 cm: within the tolerance of 2 cm
    obs[3, HEIGHTS.start + 40] = 0.125  # 2.5 cm
    obs[3, :HEIGHTS.start] = 5.0  # other terms do not count
    assert flat_ground(obs).tolist() == [True, False, True, False]
    # with the far scan the wheel rings sit at the same place, the far rings do not count
    far = torch.cat([obs, torch.full((4, 72), -0.5)], dim=1)
    far[0, -1] = 0.4
    assert flat_ground(far, far_scan=True).tolist() == [True, False, True, False]


def test_step_edges_by_hand():
    """Four robots, the first two over step tiles: the second of those reads a 5 cm edge."""
    obs = torch.zeros(4, layout.TEACHER_OBS_DIM)
    obs[[1, 3], HEIGHTS.start + 9] = 0.05
    env = SimpleNamespace(over_tile_types=lambda columns: np.array([True, True, False, False]))
    picks = over_edges_of_tiles(env, (4, 5), far_scan=False)
    assert picks(TensorDict({"teacher": obs}, batch_size=[4])).tolist() == [False, True,
                                                                            False, False]


def _standing_robots(types: list[str], levels: list[int]) -> tuple[LLCEnv, TensorDict]:
    torch.set_num_threads(1)
    n = len(types)
    env = LLCEnv(LLCEnvConfig(num_envs=n, num_threads=1, gait_lateral_lift=0.5))
    env.evaluate(np.array([TYPES.index(t) for t in types]), np.array(levels),
                 np.zeros((n, 3)), seed=0)
    for _ in range(10):
        obs, *_ = env.step(torch.zeros(n, layout.NUM_ACTIONS))
    return env, obs


def _split(alg, path, picks):
    return install_second_teacher(alg, load_checkpoint(path, layout.expected_signature), path,
                                  picks)


def test_labels_from_the_flat_teacher_on_the_flat_tile_and_from_the_teacher_on_slopes_and_bumps():
    _, obs = _standing_robots(["flat", "bumpy", "slope_down", "flat"], [0, 9, 9, 5])
    assert flat_ground(obs["teacher"]).tolist() == [True, False, False, True]
    rough, flat = LLCPolicy(TEACHER).model, LLCPolicy(FLAT_TEACHER).model
    alg = SimpleNamespace(_raw_teacher=rough, teacher=rough)
    labels = _split(alg, FLAT_TEACHER, on_flat_ground(far_scan=False))
    assert alg.teacher is labels and labels.own is rough  # the one Distillation saves
    with torch.no_grad():
        mixed, from_rough, from_flat = labels(obs), rough(obs), flat(obs)
    # the two teachers disagree on every robot, so the rows say whose label each is
    assert (from_rough - from_flat).abs().amax(dim=1).min() > 1e-3
    assert torch.equal(mixed[[0, 3]], from_flat[[0, 3]])
    assert torch.equal(mixed[[1, 2]], from_rough[[1, 2]])
    assert labels.take_other_share() == pytest.approx(0.5)
    assert labels.take_other_share() == 0.0  # counted anew after each take


def test_the_tile_under_a_map_point_by_hand():
    terrain = Terrain(heights=np.zeros((2, 2)), origin=np.array([-8.0, -8.0]))
    # 8 m tiles: column = type (flat 0-8 m, ..., stairs_up 48-56 m, stairs_down 56-64 m),
    # row = level (0-8 m ... 72-80 m); the border around them is -1
    points = np.array([[0.1, 0.1], [49.0, 3.0], [63.9, 79.9], [64.1, 3.0], [-0.1, 5.0],
                       [3.0, 80.1]])
    assert terrain.type_at(points).tolist() == [0, 6, 7, -1, -1, -1]


def test_labels_over_the_stairs_tiles_from_the_stairs_teacher_and_the_flat_one_elsewhere():
    # flat ground under the wheel rings: on the 2 m landing at the foot of the lowest stairs up,
    # in the 3 m pit of the deepest step tile
    env, obs = _standing_robots(["stairs_up", "flat", "stairs_down", "step_up"], [0, 0, 9, 9])
    assert env.over_tile_types(STAIRS_COLUMNS).tolist() == [True, False, True, False]
    assert flat_ground(obs["teacher"]).tolist() == [True, True, False, True]
    own, flat, stairs = (LLCPolicy(p).model for p in (TEACHER, FLAT_TEACHER, STAIRS_TEACHER))
    alg = SimpleNamespace(_raw_teacher=own, teacher=own)
    on_flat = _split(alg, FLAT_TEACHER, on_flat_ground(far_scan=False))
    labels = _split(alg, STAIRS_TEACHER, over_tiles(env, STAIRS_COLUMNS))
    assert alg.teacher is labels and labels.own is on_flat and on_flat.own is own
    with torch.no_grad():
        mixed, from_flat, from_stairs = labels(obs), flat(obs), stairs(obs)
    assert torch.equal(mixed[[0, 2]], from_stairs[[0, 2]])
    assert torch.equal(mixed[[1, 3]], from_flat[[1, 3]])
    assert (from_stairs - from_flat).abs().amax(dim=1).min() > 1e-3
    assert labels.take_other_share() == pytest.approx(0.5)
    assert on_flat.take_other_share() == pytest.approx(0.75)  # asked for every robot


def test_a_second_teacher_of_another_layout_is_refused():
    teacher = load_checkpoint(TEACHER, layout.expected_signature)
    other = {**teacher, "layout": layout.layout_signature(0.25)}  # another lateral lift
    with pytest.raises(CheckpointError, match="other.pt: its layout differs from the teacher's"):
        check_fits_teacher(other, teacher, "other.pt")
    check_fits_teacher(load_checkpoint(STAIRS_TEACHER, layout.expected_signature), teacher,
                       STAIRS_TEACHER)


def test_a_student_stage_with_second_teachers_saves_the_teacher_and_names_the_others(tmp_path):
    torch.set_num_threads(1)
    cfg = with_overrides(replace(StudentTrainConfig(), iterations=1, save_interval=1,
                                 num_steps_per_env=4, gradient_length=4,
                                 teacher_checkpoint=str(TEACHER),
                                 flat_teacher_checkpoint=str(FLAT_TEACHER),
                                 stairs_teacher_checkpoint=str(STAIRS_TEACHER),
                                 steps_teacher_checkpoint=str(STEPS_TEACHER)),
                         num_envs=8, num_threads=1)
    out = tmp_path / "llc_student.pt"
    train_student(cfg, tmp_path / "run", out)
    meta = json.loads(out.with_suffix(".json").read_text())
    assert meta["flat_teacher"] == str(FLAT_TEACHER) and meta["teacher"] == str(TEACHER)
    assert meta["stairs_teacher"] == str(STAIRS_TEACHER)
    assert meta["steps_teacher"] == str(STEPS_TEACHER)
    # the training state holds --teacher, which a resumed run distils from on rough ground
    saved = torch.load(training_state_path(out), weights_only=False)["teacher_state_dict"]
    for name, value in load_checkpoint(TEACHER, layout.expected_signature)["state_dict"].items():
        assert torch.equal(saved[name], value), name
    assert LLCPolicy(out).act(np.zeros((1, layout.STUDENT_OBS_DIM))).shape == (1, 16)
