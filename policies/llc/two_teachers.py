"""Distillation labels from two teachers, each where it is the better one.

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

Where are the stairs: the tile under each robot's base, from the environment's state (the
forty-fifth sitting's teacher climbs stairs at speed without the held-back falls, but falls
more on steps and slopes than the told teacher: the forty-sixth sitting's student, labelled
by it on all rough ground, took both). Stairs and steps read alike in the wheel rings.

Where are the step edges: over the step tiles, where the wheel rings do not read flat.
"""

import copy
from collections.abc import Callable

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


class SplitTeacher(nn.Module):
    """Actions of `other` for the robots that `picks(obs)` names, of `own` for the rest.

    Stands in for rsl-rl Distillation's `teacher` (called on the observation TensorDict,
    reset on dones); `own` may itself be a SplitTeacher. `take_other_share` is the share of
    the labels from `other` since its last call."""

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


def on_flat_ground(far_scan: bool) -> Callable[[object], torch.Tensor]:
    """`picks` of the flat-ground teacher: the robots whose wheel rings read flat."""
    return lambda obs: flat_ground(obs["teacher"], far_scan)


def over_tiles(env, columns: tuple[int, ...]) -> Callable[[object], torch.Tensor]:
    """`picks` of a teacher for some terrain types: the robots of the LLCEnv `env` whose
    base is over a tile of those columns now (the labels are taken on the state that the
    observation was made of)."""
    return lambda obs: torch.from_numpy(env.over_tile_types(columns))


def over_edges_of_tiles(env, columns: tuple[int, ...],
                        far_scan: bool) -> Callable[[object], torch.Tensor]:
    """`picks` of a teacher for the edges of some terrain types: the robots over a tile of
    those columns whose wheel rings do not read flat ground (the step tiles are flat but for
    their edges, and a teacher trained there need not cruise as well as the others)."""
    on_tiles = over_tiles(env, columns)
    return lambda obs: on_tiles(obs) & ~flat_ground(obs["teacher"], far_scan)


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
    `picks` names, what labelled before the rest. Alg's own teacher stays the one it saves
    and loads."""
    other = copy.deepcopy(alg._raw_teacher)
    try:
        other.load_state_dict(checkpoint["state_dict"], strict=True)
    except RuntimeError as err:
        raise CheckpointError(f"{path}: weights do not fit the teacher: {err}") from err
    other.eval()
    alg.teacher = SplitTeacher(alg.teacher, other, picks)
    return alg.teacher
