"""The belief decoder's targets and loss (policies/llc/belief.py, distillation.py), by hand."""

import pytest
import torch

from policies.llc import layout
from policies.llc.belief import column_scale, reconstruction_columns, standardized
from policies.llc.distillation import StudentDistillation
from policies.llc.widen import term_slices


def test_the_decoder_reads_the_privileged_terms_of_the_teacher_observation():
    slices = term_slices(layout.group_terms("teacher"))
    columns = reconstruction_columns()
    # C1 and C2, the ground's friction, the base velocity (3) and the four wheel contacts
    assert columns[:3] == [slices["actuator_friction"].start,
                           slices["actuator_friction"].start + 1,
                           slices["ground_friction"].start]
    assert len(columns) == 2 + 1 + 3 + 4 and len(set(columns)) == len(columns)
    # the joint friction alone: C1 and C2
    assert reconstruction_columns(terms=("actuator_friction",)) == columns[:2]


def test_only_privileged_terms_can_be_reconstructed():
    # the student observes its joint positions itself: nothing to reconstruct
    with pytest.raises(ValueError, match="cannot reconstruct leg_joint_positions"):
        reconstruction_columns(terms=("actuator_friction", "leg_joint_positions"))


def test_targets_are_standardized_by_the_rollouts_spread():
    # a column in Nm spread 0..0.6 and a 0/1 flag weigh alike; a constant column stays finite
    rollout = torch.tensor([[[0.0, 0.0, 2.0]], [[0.6, 1.0, 2.0]]])  # (steps 2, robots 1, 3)
    z = standardized(rollout[1], rollout)
    std = 0.6 / 2 ** 0.5  # torch's std of (0, 0.6): sample std
    assert torch.allclose(z[0, :2], torch.tensor([0.3 / std, 0.5 / (1 / 2 ** 0.5)]))
    assert z[0, 2] == 0.0


def test_reconstruction_loss_by_hand():
    class Stub:  # only what reconstruction_loss reads
        pass

    alg = Stub()
    alg.columns = torch.tensor([1])
    alg.decoder = torch.nn.Linear(2, 1)
    with torch.no_grad():
        alg.decoder.weight[:] = torch.tensor([[1.0, -1.0]])
        alg.decoder.bias[:] = 0.5
    hidden = torch.tensor([[1.0, 0.0], [0.0, 1.0]])  # decoder reads 1.5 and -0.5
    obs = torch.tensor([[9.0, 1.0], [9.0, 3.0]])  # column 1: mean 2, std 2 ** 0.5
    loss = StudentDistillation.reconstruction_loss(alg, hidden, obs, column_scale(obs[:, 1:]))
    target = torch.tensor([-1.0, 1.0]) / 2 ** 0.5
    expected = ((1.5 - target[0]) ** 2 + (-0.5 - target[1]) ** 2) / 2
    assert torch.isclose(loss, expected)
