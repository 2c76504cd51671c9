"""Running the recipe's pipelines (recipe.py): stages in order, each from its source's output.

Every stage trains in `runs/<pipeline>/<stage>/` (`runs` defaults to `runs/llc/` in the
repository) and exports `llc_teacher.pt` or `llc_student.pt` there. A stage's output is the
file it ships as in `out_dir` (`policies/checkpoints/` by default: the committed one, or
the one this pipeline shipped) where the stage ships one, else its run folder's export once
that has reached the stage's iterations. A stage that completes is shipped: its export (and,
for the stages that keep one, its training state) is copied to `out_dir` under its name.
"""

import logging
import shutil
import time
from pathlib import Path

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError
from policies.llc.training.recipe import PIPELINES, Stage, TellConfig, stage_named
from policies.llc.training.runs import (
    RECIPE,
    REPO,
    checkpoint_metadata,
    lineage,
    repo_path,
    training_state_path,
)

log = logging.getLogger(__name__)

RUNS = REPO / "runs" / "llc"


class StageError(RuntimeError):
    """A stage that cannot run: an unknown name, or a source or teacher without output."""


def export_name(stage: Stage) -> str:
    return "llc_student.pt" if stage.kind == "student" else "llc_teacher.pt"


def run_export(stage: Stage, pipeline: str, runs: Path) -> Path:
    return Path(runs) / pipeline / stage.name / export_name(stage)


def is_complete(path: Path, stage: Stage) -> bool:
    """Whether `path` is a finished export of `stage`."""
    if not path.is_file():
        return False
    if isinstance(stage.config, TellConfig):
        return True
    meta = checkpoint_metadata(path)
    return meta.get("stage") == stage.name and meta.get("iterations", 0) >= stage.config.iterations


def output_of(stage: Stage, pipeline: str, runs: Path, out_dir: Path) -> Path | None:
    """The checkpoint a later stage takes from `stage`, None where it has none yet."""
    if stage.ships_as and (Path(out_dir) / stage.ships_as).is_file():
        return Path(out_dir) / stage.ships_as
    path = run_export(stage, pipeline, runs)
    return path if is_complete(path, stage) else None


def _needed(stage: Stage | None, pipeline: str, runs: Path, out_dir: Path, role: str,
            of: Stage) -> Path | None:
    if stage is None:
        return None
    path = output_of(stage, pipeline, runs, out_dir)
    if path is None:
        raise StageError(f"stage {of.name!r} needs the output of the {pipeline} stage "
                         f"{stage.name!r} ({role}): run `citynav train llc-{pipeline} --stage "
                         f"{stage.name}` first")
    return path


def ship(stage: Stage, export: Path, out_dir: Path) -> Path:
    """Copy a completed stage's export (and training state) to `out_dir/stage.ships_as`."""
    target = Path(out_dir) / stage.ships_as
    target.parent.mkdir(parents=True, exist_ok=True)
    pairs = [(export, target)]
    if stage.ships_training_state:
        pairs.append((training_state_path(export), training_state_path(target)))
    for source, dest in pairs:
        for suffix in (".pt", ".json"):
            shutil.copyfile(source.with_suffix(suffix), dest.with_suffix(suffix))
    log.info("%s: shipped as %s", stage.name, repo_path(target))
    return target


def run_stage(stage: Stage, pipeline: str, runs: Path = RUNS, out_dir: Path = CHECKPOINT_DIR,
              teacher_stages: tuple[Stage, ...] | None = None,
              stages: tuple[Stage, ...] | None = None, max_wall_s: float | None = None,
              fresh: bool = False) -> dict:
    """Train (or tell) one stage from its source's output; ship it once complete."""
    stages = stages or PIPELINES[pipeline]
    teacher_stages = teacher_stages or PIPELINES["teacher"]
    source = _needed(stage_named(stages, stage.source) if stage.source else None, pipeline,
                     runs, out_dir, "its source", stage)
    out = run_export(stage, pipeline, runs)
    run_dir = out.parent
    if isinstance(stage.config, TellConfig):
        from policies.llc.training.told import tell_joint_friction

        tell_joint_friction(source, stage.config.c1, stage.config.c2, out, {
            "stage": stage.name, "recipe": RECIPE, "earlier_stages": lineage(source)})
        summary = {"stage": stage.name, "complete": True, "run_dir": str(run_dir)}
    elif stage.kind == "teacher":
        from policies.llc.training.teacher import train_teacher

        summary = train_teacher(stage.config, run_dir, out, source, stage.name, max_wall_s,
                                fresh)
    else:
        from policies.llc.training.student import train_student

        def teacher_output(name: str | None, role: str) -> Path | None:
            found = stage_named(teacher_stages, name) if name else None
            return _needed(found, "teacher", runs, out_dir, role, stage)

        summary = train_student(stage.config, run_dir, out,
                                teacher_output(stage.teacher, "its teacher"),
                                teacher_output(stage.stairs_teacher, "its stairs teacher"),
                                source, stage.name, max_wall_s, fresh)
    if summary["complete"] and stage.ships_as:
        summary["shipped"] = repo_path(ship(stage, out, out_dir))
    return summary


def run_pipeline(pipeline: str, only: str | None = None, runs: Path = RUNS,
                 out_dir: Path = CHECKPOINT_DIR, max_wall_s: float | None = None,
                 fresh: bool = False, stages: tuple[Stage, ...] | None = None,
                 teacher_stages: tuple[Stage, ...] | None = None) -> list[dict]:
    """The pipeline's stages in order (or `only` the one named), skipping those whose run
    folder holds a finished export; stops at the first stage that does not complete within
    what is left of `max_wall_s` (at least one chunk runs; running the command again resumes
    it)."""
    stages = stages or PIPELINES[pipeline]
    try:
        todo = [stage_named(stages, only)] if only else list(stages)
    except KeyError as err:
        raise StageError(err.args[0]) from None
    start, summaries, ran = time.time(), [], False
    for stage in todo:
        if not only and is_complete(run_export(stage, pipeline, runs), stage):
            summaries.append({"stage": stage.name, "complete": True, "skipped": True})
            continue
        left = None if max_wall_s is None else max_wall_s - (time.time() - start)
        if left is not None and left <= 0 and ran:
            break
        ran = True
        try:
            summary = run_stage(stage, pipeline, runs, out_dir, teacher_stages, stages, left,
                                fresh)
        except CheckpointError as err:
            raise StageError(f"stage {stage.name!r}: {err}") from err
        summaries.append(summary)
        if not summary["complete"]:
            break
    return summaries
