"""Distillation labels from a second teacher where it is the better one: the recipe's
stairs teacher labels the robots over the stairs tiles, the told teacher the rest.

The stairs teacher climbs stairs at speed without the falls of the told teacher but drives
flat ground worse (its cruise drifted), so it labels only the robots whose base is over a
stairs tile (the environment's state: stairs and steps read alike in the wheel rings).
"""

import copy
from collections.abc import Callable

import torch
from torch import nn

from policies.checkpoints import CheckpointError


class SplitTeacher(nn.Module):
    """Actions of `other` for the robots that `picks(obs)` names, of `own` for the rest.

    Stands in for rsl-rl Distillation's `teacher` (called on the observation TensorDict,
    reset on dones). `take_other_share` is the share of the labels from `other` since its
    last call."""

    def __init__(self, own: nn.Module, other: nn.Module,
                 picks: Callable[[object], torch.Tensor]):
        super().__init__()
        self.own, self.other, self.picks = own, other, picks
        self._other_labels = self._labels = 0

    def forward(self, obs) -> torch.Tensor:
        picked = self.picks(obs)
        self._other_labels += int(picked.sum())
        self._labels += picked.numel()
        return torch.where(picked[:, None], self.other(obs), self.own(obs))

    def reset(self, dones=None) -> None:
        self.own.reset(dones)
        self.other.reset(dones)

    def take_other_share(self) -> float:
        share = self._other_labels / max(self._labels, 1)
        self._other_labels = self._labels = 0
        return share


def over_tiles(env, columns: tuple[int, ...]) -> Callable[[object], torch.Tensor]:
    """`picks` of a teacher for some terrain types: the robots of the LLCEnv `env` whose
    base is over a tile of those columns now (the labels are taken on the state that the
    observation was made of)."""
    return lambda obs: torch.from_numpy(env.over_tile_types(columns))


def check_fits_teacher(checkpoint: dict, teacher_checkpoint: dict, path) -> None:
    """Refuse a second teacher (a loaded payload) whose architecture or layout differs from
    the teacher's: one student imitates both."""
    for key in ("architecture", "layout"):
        if checkpoint[key] != teacher_checkpoint[key]:
            raise CheckpointError(f"{path}: its {key} differs from the teacher's: a second "
                                  f"teacher acts through the same layout and network as the "
                                  f"teacher")


def install_second_teacher(alg, checkpoint: dict, path,
                           picks: Callable[[object], torch.Tensor]) -> SplitTeacher:
    """Put a SplitTeacher into rsl-rl's Distillation `alg`: `checkpoint`'s weights (a loaded
    payload that passed check_fits_teacher) in a copy of alg's own teacher label the robots
    `picks` names, alg's teacher the rest. Alg's own teacher stays the one it saves and
    loads."""
    other = copy.deepcopy(alg._raw_teacher)
    try:
        other.load_state_dict(checkpoint["state_dict"], strict=True)
    except RuntimeError as err:
        raise CheckpointError(f"{path}: weights do not fit the teacher: {err}") from err
    other.eval()
    alg.teacher = SplitTeacher(alg.teacher, other, picks)
    return alg.teacher
