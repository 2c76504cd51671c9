"""The belief decoder's targets: which privileged terms of the teacher the student's GRU state
reconstructs (policies/llc/distillation.py trains it), and their standardization.

The paper's student is the GRU of Miki et al. (2022), whose belief state is trained with two
losses: the teacher's actions, and a decoder that reconstructs the privileged state from it.
rsl-rl's Distillation has the first only. The committed student's COT gap to its teacher lies
in the robots with stiff joints, which the teacher observes (C1, C2) and a linear probe does
not find in the student's state (thirty-sixth sitting, docs/llc.md): this loss asks for them.
"""

import torch

from policies.llc import layout
from policies.llc.widen import term_slices

# the teacher's privileged terms the decoder reconstructs: joint friction (what the gap
# follows), the ground's grip, the base velocity and which wheels are down
RECONSTRUCTED_TERMS = ("actuator_friction", "ground_friction", "linear_velocity",
                       "wheel_contacts")


def privileged_terms(far_scan: bool = False) -> tuple[str, ...]:
    """The teacher's terms that the student does not observe: what a decoder may reconstruct."""
    student = {name for name, _ in layout.group_terms("student", far_scan)}
    return tuple(name for name, _ in layout.group_terms("teacher", far_scan)
                 if name not in student)


def reconstruction_columns(far_scan: bool = False,
                           terms: tuple[str, ...] = RECONSTRUCTED_TERMS) -> list[int]:
    """Columns of the teacher observation that the decoder reconstructs."""
    unknown = [t for t in terms if t not in privileged_terms(far_scan)]
    if unknown or not terms:
        raise ValueError(f"cannot reconstruct {', '.join(unknown) or 'no terms'}: expected "
                         f"some of the teacher's privileged terms "
                         f"({', '.join(privileged_terms(far_scan))})")
    slices = term_slices(layout.group_terms("teacher", far_scan))
    return [i for t in terms for i in range(slices[t].start, slices[t].stop)]


def column_scale(all_targets: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Mean and spread of each column over a rollout (a constant column: spread 1), so that
    a friction in Nm and a contact flag weigh alike once standardized."""
    flat = all_targets.reshape(-1, all_targets.shape[-1])
    return flat.mean(dim=0), flat.std(dim=0).clamp_min(1e-6)


def standardized(targets: torch.Tensor, all_targets: torch.Tensor) -> torch.Tensor:
    """`targets` in units of the rollout's own spread of each column."""
    mean, std = column_scale(all_targets)
    return (targets - mean) / std
