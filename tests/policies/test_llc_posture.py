"""The posture anchor of the student's distillation (policies/llc/posture.py)."""

import pytest
import torch
from rsl_rl.models import MLPModel
from rsl_rl.storage import RolloutStorage
from tensordict import TensorDict

from policies.llc import layout, posture
from policies.llc.distillation import StudentDistillation
from policies.llc.posture import CRUISE_COMMAND, command_columns, height_columns, on_flat_ground

LF_HAA, RF_HAA, WHEEL = 0, 3, 12


def test_flat_ground_is_where_the_height_samples_span_under_2_cm():
    heights = torch.tensor([[0.10, 0.10, 0.11],   # 1 cm: flat (the base's own height cancels)
                            [0.00, 0.05, 0.00],   # a 5 cm step under one wheel
                            [-0.3, -0.3, -0.3]])  # a flat floor 0.3 m lower
    assert on_flat_ground(heights).tolist() == [True, False, True]


def test_the_columns_are_the_teachers_height_samples_and_command():
    columns = height_columns()
    assert len(columns) == layout.NUM_HEIGHTS
    assert columns == list(range(columns[0], columns[0] + layout.NUM_HEIGHTS))
    # after angular velocity, gravity, 12 + 12 joint terms, 4 wheels and 16 previous actions
    assert command_columns() == [3 + 3 + 12 + 12 + 4 + 16 + i for i in range(3)]


def _rollout():
    # 2 steps x 4 robots, robot 0 teacher-driven, all at the cruise but robot 2, standing. On
    # flat ground the teacher's labels ask LF_HAA 0.1 on its own robot and 0.4 on the
    # students' (their posture, which the labels follow); robot 3's second step is on a step,
    # where its label reads 2.0. RF_HAA reads 0.2 everywhere: no offset.
    labels = torch.zeros(2, 4, layout.NUM_ACTIONS)
    labels[:, 0, LF_HAA] = 0.1
    labels[:, 1:, LF_HAA] = 0.4
    labels[1, 3, LF_HAA] = 2.0
    labels[..., RF_HAA] = 0.2
    labels[..., WHEEL] = 1.0
    flat = torch.ones(2, 4, dtype=torch.bool)
    flat[1, 3] = False
    commands = torch.tensor(CRUISE_COMMAND).repeat(2, 4, 1)
    commands[:, 2] = 0.0
    return labels, flat, torch.tensor([True, False, False, False]), commands


@pytest.fixture
def no_shrinkage(monkeypatch):
    monkeypatch.setattr(posture, "PRIOR_MASS", 0.0)


def test_at_a_command_the_offset_is_the_students_local_mean_less_the_teachers(no_shrinkage):
    labels, flat, driven, commands = _rollout()
    at_cruise = posture.offset_at(labels, flat, driven, commands)
    # at the cruise, the students' 3 flat samples there (0.4; the step's 2.0 left out, robot
    # 2 standing 1.5 / 2.5 / 0.1 = 6 kernel widths away) less the teacher's 0.1
    assert at_cruise.shape == (12,)
    assert at_cruise[LF_HAA].item() == pytest.approx(0.3, abs=1e-6)
    assert at_cruise[RF_HAA].item() == pytest.approx(0.0, abs=1e-6)


def test_few_samples_near_a_command_shrink_its_offset(monkeypatch):
    monkeypatch.setattr(posture, "PRIOR_MASS", 2.0)
    labels, flat, driven, commands = _rollout()
    # the thinner group at the cruise is the teacher's, 2 samples: 0.3 x 2 / (2 + 2)
    at_cruise = posture.offset_at(labels, flat, driven, commands)
    assert at_cruise[LF_HAA].item() == pytest.approx(0.15, abs=1e-6)


def test_the_anchor_shifts_the_students_flat_leg_labels_only(no_shrinkage):
    labels, flat, driven, commands = _rollout()
    anchored = posture.anchored_labels(labels, flat, driven, commands, gain=0.5)
    # the students' flat samples at the cruise: 0.4 - 0.5 x 0.3
    assert anchored[:, 1, LF_HAA].tolist() == pytest.approx([0.25] * 2, abs=1e-6)
    assert anchored[0, 3, LF_HAA].item() == pytest.approx(0.25, abs=1e-6)
    assert anchored[1, 3, LF_HAA].item() == pytest.approx(2.0)       # off flat ground
    assert anchored[:, 0, LF_HAA].tolist() == pytest.approx([0.1, 0.1])  # the teacher's robot
    assert torch.equal(anchored[..., WHEEL], labels[..., WHEEL])      # wheels untouched
    assert torch.allclose(anchored[..., RF_HAA], labels[..., RF_HAA], atol=1e-6)
    # standing, robot 2 has no teacher sample near its command: the kernel mass behind the
    # teacher's mean there is exp(-18) per sample, so without shrinkage the mean is still
    # the teacher's, 0.1: 0.4 - 0.5 x 0.3. With the default shrinkage it stays nearly put.
    assert anchored[:, 2, LF_HAA].tolist() == pytest.approx([0.25] * 2, abs=1e-6)


def test_where_no_teacher_stands_near_a_command_the_default_shrinkage_keeps_the_label():
    labels, flat, driven, commands = _rollout()
    anchored = posture.anchored_labels(labels, flat, driven, commands, gain=1.0)
    assert anchored[:, 2, LF_HAA].tolist() == pytest.approx([0.4] * 2, abs=1e-6)
    # at the cruise 2 teacher samples against the prior 24: 0.4 - 0.3 x 2 / 26
    assert anchored[0, 1, LF_HAA].item() == pytest.approx(0.4 - 0.3 * 2 / 26, abs=1e-6)


def test_an_offset_at_forward_speed_only_is_taken_off_there_only(no_shrinkage):
    # 20 steps x 8 robots at random commands, robots 0-3 teacher-driven, the students' LF_HAA
    # labels 0.3 off the teacher's where v_x > 1 m/s: the anchor takes it off there, and
    # leaves the reversing robots' labels (a linear fit on the command would smear it)
    generator = torch.Generator().manual_seed(0)
    commands = (torch.rand(20, 8, 3, generator=generator) * 2 - 1) * \
        torch.tensor(posture.COMMAND_SCALE)
    commands[:, :, 0] = torch.tensor([-2.0, -1.0, 1.5, 2.0] * 2)   # each robot its v_x
    commands[:, :, 1:] = 0.0
    driven = torch.arange(8) < 4
    own = ~driven[None, :].expand(20, 8)
    labels = torch.zeros(20, 8, layout.NUM_ACTIONS)
    labels[..., LF_HAA] = own * (commands[..., 0] > 1) * 0.3
    flat = torch.ones(20, 8, dtype=torch.bool)
    anchored = posture.anchored_labels(labels, flat, driven, commands, gain=1.0)
    assert anchored[:, 6:, LF_HAA].abs().max() < 1e-6     # forward: back to the teacher's 0
    assert anchored[:, 4:6, LF_HAA].abs().max() < 1e-6    # reversing: left at 0
    assert torch.equal(anchored[:, :4], labels[:, :4])


def test_the_anchor_needs_teacher_driven_robots():
    obs = TensorDict({"x": torch.zeros(4, 1)}, batch_size=[4])
    models = [MLPModel(obs, {"policy": ["x"]}, "policy", 1, hidden_dims=[4]) for _ in range(2)]
    storage = RolloutStorage("distillation", 4, 2, obs, (1,))
    with pytest.raises(ValueError, match="needs teacher-driven robots"):
        StudentDistillation(*models, storage, posture_anchor=0.5, height_columns=[0],
                            command_columns=[1])
