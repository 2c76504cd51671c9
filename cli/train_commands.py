"""`citynav train llc-teacher | llc-student`: the recipe's pipelines
(policies/llc/training/recipe.py), stage by stage, with resume."""

from pathlib import Path
from typing import Annotated

import typer

from cli.common import JsonOption, emit, fail

train_app = typer.Typer(no_args_is_help=True, help="Train the controllers (long-running).")

StageOption = Annotated[str | None, typer.Option(
    "--stage", help="Run only this stage (its source's output must exist); default: every "
    "stage in order, skipping the finished ones.")]
ListOption = Annotated[bool, typer.Option("--list", help="List the stages and exit.")]
RunsOption = Annotated[Path | None, typer.Option(
    "--runs", help="Folder of the stages' run folders (default runs/llc).")]
OutDirOption = Annotated[Path | None, typer.Option(
    "--out-dir", help="Where the shipped stages' checkpoints go (default "
    "policies/checkpoints).")]
HoursOption = Annotated[float | None, typer.Option(
    "--max-hours", help="Stop after this wall-clock time; run again to resume.")]
FreshOption = Annotated[bool, typer.Option(
    "--fresh", help="Set the stage's earlier run aside and start it again from its source.")]


def _stage_rows(pipeline: str) -> list[dict]:
    from policies.llc.training.recipe import PIPELINES, TellConfig

    rows = []
    for s in PIPELINES[pipeline]:
        row = {"stage": s.name, "source": s.source, "changes": s.note,
               "iterations": None if isinstance(s.config, TellConfig) else s.config.iterations}
        if s.teacher:
            row["teacher"] = s.teacher
        if s.stairs_teacher:
            row["stairs_teacher"] = s.stairs_teacher
        if s.ships_as:
            row["ships_as"] = s.ships_as
        rows.append(row)
    return rows


def _run(pipeline: str, stage: str | None, runs: Path | None, out_dir: Path | None,
         max_hours: float | None, fresh: bool, list_only: bool, as_json: bool) -> None:
    if list_only:
        emit({"stages": _stage_rows(pipeline)}, as_json)
        return
    if max_hours is not None and max_hours <= 0:
        fail(f"--max-hours {max_hours}: expected a positive time")
    from policies.checkpoints import CHECKPOINT_DIR
    from policies.llc.training.pipeline import RUNS, StageError, run_pipeline

    try:
        summaries = run_pipeline(pipeline, stage, runs or RUNS, out_dir or CHECKPOINT_DIR,
                                 None if max_hours is None else max_hours * 3600, fresh)
    except StageError as err:
        fail(str(err))
    emit({"stages": summaries}, as_json)


@train_app.command("llc-teacher")
def llc_teacher(stage: StageOption = None, runs: RunsOption = None, out_dir: OutDirOption = None,
                max_hours: HoursOption = None, fresh: FreshOption = False,
                list_only: ListOption = False, as_json: JsonOption = False) -> None:
    """The teacher pipeline: PPO stages on the privileged teacher, the told teacher and the
    stairs teacher (ships llc_teacher.pt, llc_teacher_told.pt, stairs_teacher.pt)."""
    _run("teacher", stage, runs, out_dir, max_hours, fresh, list_only, as_json)


@train_app.command("llc-student")
def llc_student(stage: StageOption = None, runs: RunsOption = None, out_dir: OutDirOption = None,
                max_hours: HoursOption = None, fresh: FreshOption = False,
                list_only: ListOption = False, as_json: JsonOption = False) -> None:
    """The student pipeline: DAgger stages on the GRU student from the teacher pipeline's
    stages (ships llc_student.pt)."""
    _run("student", stage, runs, out_dir, max_hours, fresh, list_only, as_json)


@train_app.command("hlc")
def hlc(stage: Annotated[str, typer.Option(
            "--stage", help="surrogate: PPO from scratch on the LLC's identified response; "
            "full: fine-tuning in MuJoCo with the frozen LLC, from the surrogate stage's "
            "export.")] = "surrogate",
        iterations: Annotated[int | None, typer.Option(
            help="Stop after this many iterations (default: the recipe's).")] = None,
        num_envs: Annotated[int | None, typer.Option(
            help="Robots stepped together (default: the recipe's).")] = None,
        runs: Annotated[Path | None, typer.Option(
            "--runs", help="Folder of the stages' run folders (default runs/hlc).")] = None,
        out: Annotated[Path | None, typer.Option(
            "--out", help="The exported checkpoint (default policies/checkpoints/hlc.pt).")
        ] = None,
        max_hours: HoursOption = None, fresh: FreshOption = False,
        as_json: JsonOption = False) -> None:
    """The navigation policy (HLC): one stage of policies/hlc/training/recipe.py, with
    progress, a checkpoint every few iterations and resume."""
    from policies.checkpoints import CheckpointError

    if stage not in ("surrogate", "full"):
        fail(f"--stage {stage}: expected surrogate or full")
    if max_hours is not None and max_hours <= 0:
        fail(f"--max-hours {max_hours}: expected a positive time")
    for name, value in (("--iterations", iterations), ("--num-envs", num_envs)):
        if value is not None and value < 1:
            fail(f"{name} {value}: expected a positive number")
    from policies.hlc.training.train import OUT, RUNS, train_hlc

    try:
        summary = train_hlc(stage, runs or RUNS, out or OUT, iterations, num_envs,
                            None if max_hours is None else max_hours * 3600, fresh)
    except CheckpointError as err:
        fail(str(err))
    emit(summary, as_json)
