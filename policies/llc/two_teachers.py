"""Distillation labels from two teachers: one for flat ground, the other for the rest.

Teachers good at different places: the thirtieth sitting's held-std teacher
(`candidates/thirtieth`) drives flat ground at COT 0.099 / 0.095 but fell 8 times in 200
mixed episodes; the committed teacher 0.1055 / 0.1018 and 6 times. A student distilled
from the first alone kept most of its COT and fell 11 times (thirty-first sitting,
docs/llc.md). With labels from the flat-ground teacher only where the ground is flat, a
student can learn both: it sees the same height rings, so it can tell where it is.

Where is flat ground: the teacher observation's own wheel rings (0.48 m around each wheel),
whose heights are `base_z - terrain_z - nominal` and so all equal on a plane, whatever the
base's pitch and roll. A step or a stair edge enters the rings 0.3 s before a front wheel
meets it at 1.5 m/s, so the rough-ground teacher labels every approach to an edge.
"""

import copy

import torch
from torch import nn

from policies.checkpoints import CheckpointError
from policies.llc import layout
from policies.llc.widen import term_slices

# m of spread (max - min) of the wheel rings' heights that still counts as flat: the flat
# tiles and the border read 0; the bumpy tiles' lowest level (1 cm bumps) reads 1-2 cm; a
# 5 cm step in any ring is rough
FLAT_TOLERANCE_M = 0.02


def flat_ground(teacher_obs: torch.Tensor, far_scan: bool = False,
                tolerance: float = FLAT_TOLERANCE_M) -> torch.Tensor:
    """(n,) bool: the robots whose wheel rings (teacher observation rows) read flat ground."""
    heights = teacher_obs[:, term_slices(layout.group_terms("teacher", far_scan))["heights"]]
    return heights.amax(dim=1) - heights.amin(dim=1) <= tolerance


class FlatGroundTeacher(nn.Module):
    """Actions of `flat` for the robots on flat ground, of `rough` for the others.

    Stands in for rsl-rl Distillation's `teacher` (called on the observation TensorDict,
    reset on dones); `rough` stays the algorithm's own teacher, which it saves and loads.
    `flat_share` is the share of the labels from `flat` since the last `take_flat_share`."""

    def __init__(self, rough: nn.Module, flat: nn.Module, far_scan: bool = False):
        super().__init__()
        self.rough, self.flat, self.far_scan = rough, flat, far_scan
        self._flat_labels = self._labels = 0

    def forward(self, obs) -> torch.Tensor:
        on_flat = flat_ground(obs["teacher"], self.far_scan)
        self._flat_labels += int(on_flat.sum())
        self._labels += on_flat.numel()
        return torch.where(on_flat[:, None], self.flat(obs), self.rough(obs))

    def reset(self, dones=None) -> None:
        self.rough.reset(dones)
        self.flat.reset(dones)

    def take_flat_share(self) -> float:
        share = self._flat_labels / max(self._labels, 1)
        self._flat_labels = self._labels = 0
        return share


def install_flat_ground_teacher(alg, flat_checkpoint: dict, teacher_checkpoint: dict,
                                flat_path, far_scan: bool) -> FlatGroundTeacher:
    """Put a FlatGroundTeacher into rsl-rl's Distillation `alg`: its own teacher labels rough
    ground, a copy of it with `flat_checkpoint`'s weights flat ground. The two checkpoints
    (loaded payloads) must share architecture and layout: one student imitates both."""
    for key in ("architecture", "layout"):
        if flat_checkpoint[key] != teacher_checkpoint[key]:
            raise CheckpointError(f"{flat_path}: its {key} differs from the teacher's: the "
                                  f"flat-ground teacher acts through the same layout and "
                                  f"network as the teacher")
    flat = copy.deepcopy(alg._raw_teacher)
    try:
        flat.load_state_dict(flat_checkpoint["state_dict"], strict=True)
    except RuntimeError as err:
        raise CheckpointError(f"{flat_path}: weights do not fit the teacher: {err}") from err
    flat.eval()
    alg.teacher = FlatGroundTeacher(alg._raw_teacher, flat, far_scan)
    return alg.teacher
