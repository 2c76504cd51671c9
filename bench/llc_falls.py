"""`citynav bench llc-falls`: the student's falls beside its teacher's, on the same robots.

The fall-rate rollout of `bench llc` (the same tiles, robots and commands for a seed), run
twice: the student acting while its teacher labels every state it meets (the squared
difference of their actions, as DAgger scores it), then the teacher acting. Each fall is
then one the two share (the same robot falls under both) or one of a single policy's own;
and the student's imitation error over the windows before its falls, against its mean,
tells whether it strays from its teacher on the way to them.
"""

from pathlib import Path

import numpy as np
import torch

from bench.llc import (
    MIXED_EPISODES,
    MIXED_SECONDS,
    MIXED_SECTION,
    bench_env,
    mixed_tiles,
    rollout,
)
from policies.checkpoints import CHECKPOINT_DIR, CheckpointError
from policies.llc.policy import LLCPolicy
from policies.llc.training.terrain import TYPES
from sim.robot import constants as rc

# seconds before a fall, (from, to): the windows the label error is averaged over
WINDOWS_S = ((2.0, 1.0), (1.0, 0.5), (0.5, 0.1), (0.1, 0.0))


def fall_overlap(student_fell: np.ndarray, teacher_fell: np.ndarray) -> dict[str, list[int]]:
    """The robots that fall under both policies, under the student only, the teacher only."""
    return {"shared": np.flatnonzero(student_fell & teacher_fell).tolist(),
            "student_only": np.flatnonzero(student_fell & ~teacher_fell).tolist(),
            "teacher_only": np.flatnonzero(~student_fell & teacher_fell).tolist()}


def error_before_falls(error: np.ndarray, fell_at: np.ndarray, robots: list[int],
                       windows_s=WINDOWS_S) -> list[float | None]:
    """Mean of `error` (steps, n) over each window (start, end) s before the falls of
    `robots`: the samples a steps before the falling step (a = 0), end <= a * dt < start,
    cut at the episode's start; None where there are none."""
    means = []
    for start, end in windows_s:
        samples = []
        for r in robots:
            lo = max(fell_at[r] - round(start / rc.LLC_DT) + 1, 0)
            hi = max(fell_at[r] - round(end / rc.LLC_DT) + 1, 0)
            samples.append(error[lo:hi, r])
        samples = [x for x in samples if len(x)]
        means.append(round(float(np.concatenate(samples).mean()), 4) if samples else None)
    return means


def run_llc_falls_bench(seed: int = 1, folder: Path | None = None,
                        teacher: Path | None = None) -> dict:
    """The figures of the module docstring for the student in `folder` (default: the
    committed one) and `teacher` (default: `llc_teacher.pt` beside it)."""
    folder = folder or CHECKPOINT_DIR
    torch.set_num_threads(1)
    n = MIXED_EPISODES
    student = LLCPolicy.load("llc", n, folder)
    labeller = LLCPolicy(teacher or folder / "llc_teacher.pt", n)
    if labeller.group != "teacher" or student.group != "student":
        raise CheckpointError("expected a student checkpoint and a teacher checkpoint")
    if labeller.lateral_lift != student.lateral_lift:
        raise CheckpointError("the student and the teacher act through different gait priors: "
                              "not a student and its teacher")
    env = bench_env(student, n, seed)
    types, levels = mixed_tiles(n, n)
    env.command_scale = 1.0
    logs = {name: rollout(env, policy, MIXED_SECONDS, types, levels, None,
                          [seed, MIXED_SECTION], labeller=labeller if name == "student" else None)
            for name, policy in (("student", student), ("teacher", labeller))}
    fell = {name: log["fell_at"] < log["steps"] for name, log in logs.items()}
    overlap = fall_overlap(fell["student"], fell["teacher"])
    s = logs["student"]
    error, followed = s["label_error"], s["followed"]

    def tiles(robots):
        return [f"{r}:{TYPES[types[r]]}:{levels[r]}" for r in robots]

    return {"seed": seed, "teacher": str(teacher or folder / "llc_teacher.pt"),
            "student_falls": int(fell["student"].sum()),
            "teacher_falls": int(fell["teacher"].sum()),
            **{f"{k}_falls": len(v) for k, v in overlap.items()},
            "falls_robot_tile_level": {k: tiles(v) for k, v in overlap.items()},
            "label_error_mean": round(float(error[followed].mean()), 4),
            "label_error_median": round(float(np.median(error[followed])), 4),
            "label_error_windows_s": [list(w) for w in WINDOWS_S],
            "label_error_before_shared_falls": error_before_falls(
                error, s["fell_at"], overlap["shared"]),
            "label_error_before_student_only_falls": error_before_falls(
                error, s["fell_at"], overlap["student_only"])}
