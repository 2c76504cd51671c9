"""The posture anchor of the student's distillation (policies/llc/distillation.py).

On flat ground the teacher's labels follow the leg posture of the state they are asked on:
on a student's states whose front hips sit 0.2 rad off the teacher's own cruise, the labels
ask for that offset (forty-second sitting, docs/llc.md). The DAgger loss is then flat along
the posture, and a student's posture random-walks from one checkpoint to the next (the front
hips by 0.2-0.5 rad in 60 iterations), its cruise COT with it.

The walk depends on the command: the front hips move at forward speeds, by different amounts
at 0.5 and 1.5 m/s, and stay at the teacher's standing and reversing (forty-third sitting).
One mean over all of flat ground, or a linear fit on the command, sees little of it: a
command near the cruise is about 1 % of the samples. So the offset is taken locally: the
teacher-driven robots (`teacher_driven_share`) show the teacher's own posture, and at each
student-driven sample's command the kernel-weighted mean of the leg labels on flat ground
near that command is taken over each group (Nadaraya-Watson, a Gaussian kernel in the
command scaled by its ranges). The student-driven robots' leg labels are shifted by `gain`
times the two means' difference, shrunk where few samples lie near the command. The labels
then ask each state for a posture a little nearer the teacher's at its command, and the
student's is pulled back to it; the wheels, and every sample off flat ground, keep the
teacher's labels as they are. At gain 0.5 this halved the walk, without pinning it
(forty-third sitting: near the cruise the teacher-driven group is a few robots an update).
"""

import torch

from policies.llc import layout
from policies.llc.widen import term_slices
from sim.robot import constants as rc

LEG_ACTIONS = slice(0, len(rc.LEG_JOINTS))  # the leg joint targets lead the action
FLAT_SPREAD_M = 0.02  # a robot is on flat ground where its height samples span less
COMMAND_SCALE = (2.5, 1.2, 1.5)  # the command ranges' half widths: the kernel's units
KERNEL_WIDTH = 0.1  # in those units: 0.25 m/s of v_x, 0.12 m/s of v_y, 0.15 rad/s of omega_z
# kernel mass (about samples) at which an offset counts half: few samples near a command, a
# noisy mean of a robot or two, shrunk towards no shift
PRIOR_MASS = 24.0
CRUISE_COMMAND = (1.5, 0.0, 0.0)  # where training logs the offset (bench llc-labels' cruise)
# the joints whose offset training logs: the front hips, the pair found to walk
LOGGED_JOINTS = ("LF_HAA", "RF_HAA")
LOGGED_COLUMNS = [rc.LEG_JOINTS.index(name) for name in LOGGED_JOINTS]


def _columns(term: str, far_scan: bool) -> list[int]:
    piece = term_slices(layout.group_terms("teacher", far_scan))[term]
    return list(range(piece.start, piece.stop))


def height_columns(far_scan: bool = False) -> list[int]:
    """Columns of the teacher observation holding the noiseless height samples at the wheels."""
    return _columns("heights", far_scan)


def command_columns(far_scan: bool = False) -> list[int]:
    """Columns of the teacher observation holding the command (v_x, v_y, omega_z)."""
    return _columns("command", far_scan)


def on_flat_ground(heights: torch.Tensor, spread_m: float = FLAT_SPREAD_M) -> torch.Tensor:
    """(..., points) -> (...): whether the height samples around the wheels lie within
    `spread_m` of each other (they are relative to the base, so a flat floor reads one value)."""
    return (heights.amax(dim=-1) - heights.amin(dim=-1)) < spread_m


def local_means(at: torch.Tensor, commands: torch.Tensor, legs: torch.Tensor
                ) -> tuple[torch.Tensor, torch.Tensor]:
    """(q, 3), (n, 3), (n, legs) -> (q, legs), (q,): the kernel-weighted mean of `legs` near
    each command of `at`, and the kernel mass there (1 a sample at the very command)."""
    scale = commands.new_tensor(COMMAND_SCALE)
    distance = torch.cdist(at / scale, commands / scale)
    weights = torch.exp(-0.5 * (distance / KERNEL_WIDTH) ** 2)
    mass = weights.sum(dim=1)
    return weights @ legs / mass.clamp_min(1e-9)[:, None], mass


def posture_offset(labels: torch.Tensor, flat: torch.Tensor, teacher_driven: torch.Tensor,
                   commands: torch.Tensor, at: torch.Tensor) -> torch.Tensor | None:
    """(steps, robots, actions), (steps, robots), (robots,), (steps, robots, 3), (q, 3) ->
    (q, legs): at each command of `at`, the student-driven robots' local mean leg label on
    flat ground less the teacher-driven robots', shrunk by the kernel mass behind the thinner
    of the two; None where either group has no flat sample."""
    driven = teacher_driven[None, :].expand_as(flat)
    own, teachers = flat & ~driven, flat & driven
    if not own.any() or not teachers.any():
        return None
    legs = labels[..., LEG_ACTIONS]
    own_mean, own_mass = local_means(at, commands[own], legs[own])
    teacher_mean, teacher_mass = local_means(at, commands[teachers], legs[teachers])
    mass = torch.minimum(own_mass, teacher_mass)
    return (own_mean - teacher_mean) * (mass / (mass + PRIOR_MASS))[:, None]


def offset_at(labels, flat, teacher_driven, commands, command=CRUISE_COMMAND
              ) -> torch.Tensor | None:
    """(legs,): the posture offset at one command (None: no flat sample in a group)."""
    offset = posture_offset(labels, flat, teacher_driven, commands,
                            commands.new_tensor([command]))
    return None if offset is None else offset[0]


def anchored_labels(labels: torch.Tensor, flat: torch.Tensor, teacher_driven: torch.Tensor,
                    commands: torch.Tensor, gain: float) -> torch.Tensor:
    """The labels with `gain` times the posture offset at each sample's command taken off
    the leg labels of the student-driven robots on flat ground."""
    own = flat & ~teacher_driven[None, :]
    if gain <= 0 or not own.any():
        return labels
    # a robot keeps its command for seconds: the offsets once per distinct command
    distinct, which = torch.unique(commands[own], dim=0, return_inverse=True)
    offset = posture_offset(labels, flat, teacher_driven, commands, distinct)
    if offset is None:
        return labels
    anchored = labels.clone()
    anchored[..., LEG_ACTIONS][own] -= gain * offset[which]
    return anchored
