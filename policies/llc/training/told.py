"""A teacher told a fixed joint friction (C1, C2): the recipe's "told" and "stairs" stages.

The teacher observes each robot's joint friction; the student cannot (a probe found little
of it in the GRU state), so DAgger teaches it the mean of the teacher's behaviours over the
frictions it cannot tell apart. A teacher told one friction for every robot acts the same
whatever the robot's: a behaviour that the student can imitate exactly. Told stiff joints,
the teacher also drives cheaper on every robot (it keeps its legs still).

The telling is exact weight surgery: the two observation columns enter the MLP only through
the first layer, after the observation normalizer, so their weights are folded into that
layer's bias at the told value and then zeroed. The checkpoint keeps the teacher's
architecture and layout, and everything that loads a teacher loads it. A told PPO stage
(`LLCEnvConfig.actor_told_friction`) trains an actor that reads the told columns
(`TOLD_TEACHER_GROUP`) and exports it folded the same way.
"""

import json
from pathlib import Path

import numpy as np
import torch

from policies.checkpoints import CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout

FIRST_LAYER = "mlp.0"
NORMALIZER_EPS = 1e-2  # rsl-rl's EmpiricalNormalization: (x - mean) / (std + eps)
# The teacher's observations with the joint friction told: what the actor of a told PPO
# stage reads; the teacher's layout.
TOLD_TEACHER_GROUP = "teacher_told"
FRICTION_COLUMNS = layout.term_slices(layout.TEACHER_TERMS)["actuator_friction"]


def checked_friction(c1: float, c2: float) -> tuple[float, float]:
    """(C1, C2) if both are joint frictions a teacher may be told, else a ValueError."""
    if not (0.0 <= c1 <= 1.0 and 0.0 <= c2 <= 5.0):
        raise ValueError(f"C1 {c1}, C2 {c2}: expected 0..1 Nms/rad and 0..5 Nm")
    return c1, c2


def told_observation(teacher_obs: np.ndarray, values) -> np.ndarray:
    """(n, teacher obs dim): the teacher's observations with every robot's joint friction
    replaced by `values` (C1, C2): what the actor of a told PPO stage reads."""
    told = teacher_obs.copy()
    told[:, FRICTION_COLUMNS] = values
    return told


def told_actor_weights(weights: dict, told) -> dict:
    """A told PPO run's actor (`told`: its actor_told_friction) as its checkpoints hold it:
    the friction columns folded in at the told values, so that it acts as trained whatever
    friction it is shown; an actor that was not told (`told` None) as it is."""
    if told is None:
        return weights
    return told_state_dict(weights, FRICTION_COLUMNS, torch.tensor(told, dtype=torch.float32))


def told_state_dict(state_dict: dict, columns: slice, values: torch.Tensor) -> dict:
    """The teacher's weights with the observation `columns` fixed at `values` (raw units)."""
    out = {k: v.clone() for k, v in state_dict.items()}
    mean = out["obs_normalizer._mean"][0, columns]
    std = out["obs_normalizer._std"][0, columns]
    weight, bias = out[f"{FIRST_LAYER}.weight"], out[f"{FIRST_LAYER}.bias"]
    bias += weight[:, columns] @ ((values - mean) / (std + NORMALIZER_EPS))
    weight[:, columns] = 0.0
    return out


def tell_joint_friction(teacher: Path, c1: float, c2: float, out: Path,
                        metadata: dict | None = None) -> dict:
    """Write `out` (+ .json): `teacher` told C1 = `c1` Nms/rad and C2 = `c2` Nm; `metadata`
    (the stage's record) goes into the .json beside the teacher's own."""
    teacher, out = Path(teacher), Path(out)
    if out.resolve() == teacher.resolve():
        raise ValueError(f"{out}: that is the teacher; it would be overwritten")
    c1, c2 = checked_friction(c1, c2)
    payload = load_checkpoint(teacher, layout.expected_signature)
    arch = payload["architecture"]
    if arch.get("obs_group") != "teacher":
        raise CheckpointError(f"{teacher}: not a teacher checkpoint (its group is "
                              f"{arch.get('obs_group')!r})")
    weights = told_state_dict(payload["state_dict"], FRICTION_COLUMNS, torch.tensor([c1, c2]))
    meta_path = teacher.with_suffix(".json")
    meta = json.loads(meta_path.read_text()) if meta_path.is_file() else {}
    told = {"c1_nms_per_rad": c1, "c2_nm": c2}
    meta = {k: v for k, v in meta.items() if k not in ("architecture", "layout", "code_version")}
    save_checkpoint(out, weights, arch, payload["layout"],
                    {**meta, **(metadata or {}), "told_joint_friction": told})
    return {"out": str(out), **told}
