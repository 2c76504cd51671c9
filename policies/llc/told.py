"""`citynav train llc-tell`: a teacher checkpoint told a fixed joint friction (C1, C2).

The teacher observes each robot's joint friction; the student cannot (a probe finds little
of it in the GRU state, thirty-sixth and thirty-seventh sittings, docs/llc.md), so DAgger
teaches it the mean of the teacher's behaviours over the frictions it cannot tell apart, and
its COT gap to the teacher lies in the stiff-jointed robots. The teacher told one friction
for every robot acts the same whatever the robot's: a behaviour that the student can imitate
exactly. Told stiff joints, the committed teacher also drives cheaper on every robot (it
keeps its legs still), which is what a student distilled from it should inherit.

The telling is exact weight surgery: the two observation columns enter the MLP only through
the first layer, after the observation normalizer, so their weights are folded into that
layer's bias at the told value and then zeroed. The checkpoint keeps the teacher's
architecture and layout, and everything that loads a teacher loads it.
"""

import json
from pathlib import Path

import numpy as np
import torch

from policies.checkpoints import CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.widen import term_slices

FIRST_LAYER = "mlp.0"
NORMALIZER_EPS = 1e-2  # rsl-rl's EmpiricalNormalization: (x - mean) / (std + eps)


def checked_friction(c1: float, c2: float) -> tuple[float, float]:
    """(C1, C2) if both are joint frictions a teacher may be told, else a ValueError."""
    if not (0.0 <= c1 <= 1.0 and 0.0 <= c2 <= 5.0):
        raise ValueError(f"C1 {c1}, C2 {c2}: expected 0..1 Nms/rad and 0..5 Nm")
    return c1, c2


def friction_columns(far_scan: bool) -> slice:
    """The joint friction's (C1, C2) columns in the teacher's observation."""
    return term_slices(layout.group_terms("teacher", far_scan))["actuator_friction"]


def told_observation(teacher_obs: np.ndarray, far_scan: bool, values) -> np.ndarray:
    """(n, teacher obs dim): the teacher's observations with every robot's joint friction
    replaced by `values` (C1, C2): what the actor of a told PPO stage reads."""
    told = teacher_obs.copy()
    told[:, friction_columns(far_scan)] = values
    return told


def told_actor_weights(weights: dict, told, far_scan: bool) -> dict:
    """A told PPO run's actor (`told`: its run's actor_told_friction) as its checkpoints hold
    it: the friction columns folded in at the told values, so that it acts as trained
    whatever friction it is shown; an actor that was not told (`told` None) as it is."""
    if told is None:
        return weights
    return told_state_dict(weights, friction_columns(far_scan),
                           torch.tensor(told, dtype=torch.float32))


def told_state_dict(state_dict: dict, columns: slice, values: torch.Tensor) -> dict:
    """The teacher's weights with the observation `columns` fixed at `values` (raw units)."""
    out = {k: v.clone() for k, v in state_dict.items()}
    mean = out["obs_normalizer._mean"][0, columns]
    std = out["obs_normalizer._std"][0, columns]
    weight, bias = out[f"{FIRST_LAYER}.weight"], out[f"{FIRST_LAYER}.bias"]
    bias += weight[:, columns] @ ((values - mean) / (std + NORMALIZER_EPS))
    weight[:, columns] = 0.0
    return out


def tell_joint_friction(teacher: Path, c1: float, c2: float, out: Path) -> dict:
    """Write `out` (+ .json): `teacher` told C1 = `c1` Nms/rad and C2 = `c2` Nm."""
    teacher, out = Path(teacher), Path(out)
    if out.resolve() == teacher.resolve():
        raise ValueError(f"--out {out}: that is the teacher; it would be overwritten")
    c1, c2 = checked_friction(c1, c2)
    payload = load_checkpoint(teacher, layout.expected_signature)
    arch = payload["architecture"]
    if arch.get("obs_group") != "teacher":
        raise CheckpointError(f"{teacher}: not a teacher checkpoint (its group is "
                              f"{arch.get('obs_group')!r})")
    columns = friction_columns(layout.far_scan_of(payload["layout"]))
    weights = told_state_dict(payload["state_dict"], columns, torch.tensor([c1, c2]))
    meta_path = teacher.with_suffix(".json")
    meta = json.loads(meta_path.read_text()) if meta_path.is_file() else {}
    told = {"teacher": str(teacher), "c1_nms_per_rad": c1, "c2_nm": c2,
            "command": f"citynav train llc-tell {teacher} --c1 {c1} --c2 {c2} --out {out}"}
    meta = {k: v for k, v in meta.items() if k not in ("architecture", "layout", "code_version")}
    save_checkpoint(out, weights, arch, payload["layout"], {**meta, "told_joint_friction": told})
    return {"out": str(out), **told}
