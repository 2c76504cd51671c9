"""`citynav train llc-teacher | llc-student | llc-finetune | llc-pick | llc-tell`: training with
progress, checkpoints and resume, a run's saved checkpoint exported, and a teacher told a joint
friction."""

from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer

from cli.common import JsonOption, emit, fail

train_app = typer.Typer(no_args_is_help=True, help="Train the controllers (long-running).")

RUNS = Path(__file__).resolve().parents[1] / "runs"
Iterations = Annotated[int | None, typer.Option(help="PPO/DAgger iterations (total).")]
Envs = Annotated[int, typer.Option("--num-envs", help="Parallel simulations.")]
Hours = Annotated[float, typer.Option("--max-hours", help="Stop after this wall-clock time.")]
RunDir = Annotated[Path | None, typer.Option("--run-dir", help="Folder of the training run.")]
Out = Annotated[Path | None, typer.Option("--out", help="Exported checkpoint path.")]
Fresh = Annotated[bool, typer.Option("--fresh", help="Do not resume from the run folder.")]
LearningEpochs = Annotated[int | None, typer.Option(
    "--learning-epochs", help="Passes over each rollout (default: teacher 5 PPO epochs; "
    "student 1, one gradient step per iteration).")]
LateralShare = Annotated[float | None, typer.Option(
    "--lateral-share", help="Share of sampled commands with a sideways component (default "
    "0.3; a run that goes on from a checkpoint keeps its share).")]
FlatShare = Annotated[float | None, typer.Option(
    "--flat-share", help="Share of the terrain resets drawn onto flat ground on top of the "
    "terrain filter's own (default 0; a resumed run does not keep it: give it again).")]
StairsShare = Annotated[float | None, typer.Option(
    "--stairs-share", help="Share of the terrain resets drawn onto the stairs on top of the "
    "terrain filter's own, spread by its weights (default 0; like --flat-share, give it again "
    "on resuming).")]
StepsShare = Annotated[float | None, typer.Option(
    "--steps-share", help="Share of the terrain resets drawn onto the step tiles (up and "
    "down), as --stairs-share (default 0; give it again on resuming).")]


def parse_scales(pairs: list[str]) -> dict[str, float]:
    """{"name": scale} from ["name=scale", ...]."""
    scales = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        try:
            scales[name.strip()] = float(value)
        except ValueError:
            sep = ""
        if not sep:
            raise ValueError(f"--reward {pair!r}: expected NAME=SCALE, e.g. torque=1e-5")
    return scales


def parse_widths(text: str) -> tuple[int, ...]:
    """(256, 128, 64) from "256,128,64"."""
    try:
        widths = tuple(int(w) for w in text.split(","))
    except ValueError:
        widths = ()
    if not widths or min(widths) < 1:
        raise ValueError(f"--hidden-dims {text!r}: expected layer widths, e.g. 256,128,64")
    return widths


def given_settings(scales: dict[str, float], share: float | None) -> frozenset[str]:
    """The environment settings this command line chose: a run that goes on from a
    checkpoint takes the others (reward scales, sideways share) from it."""
    return frozenset(scales) | ({"lateral_probability"} if share is not None else set())


def parse_friction(text: str) -> tuple[float, float]:
    """'C1,C2' (Nms/rad, Nm) -> the joint friction a told actor sees."""
    from policies.llc.told import checked_friction
    try:
        c1, c2 = (float(x) for x in text.split(","))
    except ValueError:
        raise ValueError(f"--told-friction {text!r}: expected C1,C2, e.g. 0.15,0.45") from None
    return checked_friction(c1, c2)


def _checked_share(option: str, share: float) -> float:
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"{option} {share}: expected a share from 0 to 1")
    return share


def with_lateral_share(cfg, share: float | None):
    """A copy of a train config whose commands have a sideways component this often."""
    if share is None:
        return cfg
    from policies.llc.train import with_overrides
    return with_overrides(cfg, lateral_probability=_checked_share("--lateral-share", share))


def with_terrain_shares(cfg, flat: float | None, stairs: float | None = None,
                        steps: float | None = None):
    """A copy of a train config whose terrain resets go onto flat ground, onto the stairs and
    onto the steps this much more."""
    given = {"flat_share": ("--flat-share", flat), "stairs_share": ("--stairs-share", stairs),
             "steps_share": ("--steps-share", steps)}
    shares = {key: _checked_share(option, share) for key, (option, share) in given.items()
              if share is not None}
    if not shares:
        return cfg
    from policies.llc.train import with_overrides
    curriculum = replace(cfg.env.curriculum, **shares)
    if curriculum.drawn_shares() > 1.0:
        raise ValueError(f"--flat-share {curriculum.flat_share}, --stairs-share "
                         f"{curriculum.stairs_share} and --steps-share "
                         f"{curriculum.steps_share}: expected at most 1 together")
    return with_overrides(cfg, curriculum=curriculum)


def with_env_options(cfg, num_envs: int, lateral: float | None, flat: float | None,
                     stairs: float | None, steps: float | None):
    """A train config with the command line's robot count, sideways share and terrain
    shares; a bad share fails the command with a one-line reason."""
    from policies.llc.train import with_overrides
    try:
        return with_terrain_shares(with_lateral_share(with_overrides(cfg, num_envs=num_envs),
                                                      lateral), flat, stairs, steps)
    except ValueError as err:
        fail(str(err))


def given(**options) -> dict:
    """The config changes of the options the command line gave (those not None)."""
    return {field: value for field, value in options.items() if value is not None}


def check_within(flag: str, value: float | None, low: float, high: float, *,
                 above_low: bool = False, noun: str = "", unit: str = "") -> None:
    """Fail the command with a one-line reason where a given option lies outside low..high
    (`above_low`: low itself outside too)."""
    if value is None or (low < value <= high if above_low else low <= value <= high):
        return
    span = f"above {low:g}, at most {high:g}" if above_low else f"{low:g} to {high:g}"
    fail(f"{flag} {value}: expected {noun + ' ' if noun else ''}{span}{unit}")


def path_text(path: Path | None) -> str | None:
    return None if path is None else str(path)


# rad of HFE at mid-swing; the knee bends twice that, and 0.8 already folds it by 1.6 rad
MAX_LATERAL_LIFT = 0.8


@train_app.command("llc-teacher")
def llc_teacher(iterations: Iterations = None, num_envs: Envs = 512, max_hours: Hours = 2.0,
                run_dir: RunDir = None, out: Out = None, fresh: Fresh = False,
                widen_from: Annotated[Path | None, typer.Option(
                    "--widen-from", help="Start from this teacher checkpoint (and its training "
                    "state), trained before observation terms were added.")] = None,
                new_stage_from: Annotated[Path | None, typer.Option(
                    "--new-stage-from", help="Start a new stage (its own wall-clock budget) "
                    "from this teacher checkpoint and its training state, with this "
                    "command's --lateral-lift.")] = None,
                hidden_dims: Annotated[str | None, typer.Option(
                    "--hidden-dims", help="Actor and critic MLP widths, e.g. 256,128,64 "
                    "(default 512,256,128).")] = None,
                learning_epochs: LearningEpochs = None,
                reward: Annotated[list[str] | None, typer.Option(
                    "--reward", help="NAME=SCALE: the scale of a reward term (repeatable), "
                    "e.g. wheel_power_circulation=3e-3; a run that goes on from a checkpoint "
                    "keeps its scales for the terms not named.")] = None,
                lateral_lift: Annotated[float | None, typer.Option(
                    "--lateral-lift", help="Lift of the sideways trot's swing legs, rad of HFE "
                    "(default 0.25); a resumed or widened run keeps its checkpoint's.")] = None,
                lateral_share: LateralShare = None,
                flat_share: FlatShare = None,
                stairs_share: StairsShare = None,
                steps_share: StepsShare = None,
                desired_kl: Annotated[float | None, typer.Option(
                    "--desired-kl", help="KL target of PPO's adaptive learning rate "
                    "(default 0.01, the paper's).")] = None,
                std_scale: Annotated[float | None, typer.Option(
                    "--std-scale", help="With --new-stage-from: start the stage with its "
                    "source's action std times this (above 0, at most 3; default 1): under 1 "
                    "to drift less, over 1 to explore a new gait. PPO improves the policy "
                    "with that exploration noise on.")] = None,
                hold_std: Annotated[bool, typer.Option(
                    "--hold-std", help="Keep the action std where the run has it (not "
                    "learned); give it again on resuming.")] = False,
                far_scan: Annotated[bool, typer.Option(
                    "--far-scan", help="Observe heights on rings around the base out to "
                    "1.5 m as well; a source checkpoint without them is widened into them, "
                    "a resumed run keeps its checkpoint's scan.")] = False,
                told_friction: Annotated[str | None, typer.Option(
                    "--told-friction", help="C1,C2 (Nms/rad, Nm): the actor sees this joint "
                    "friction for every robot, the critic each robot's own, as the student "
                    "cannot read it; the checkpoint is exported told (see llc-tell). A run "
                    "that goes on keeps its checkpoint's.")] = None,
                as_json: JsonOption = False) -> None:
    """Privileged teacher MLP with PPO on the parameterized terrains."""
    from policies.checkpoints import CheckpointError
    from policies.llc.train import (
        TeacherTrainConfig,
        train_teacher,
        with_overrides,
        with_reward_scales,
    )

    cfg = with_overrides(TeacherTrainConfig(max_wall_s=max_hours * 3600), num_envs=num_envs,
                         far_scan=far_scan)
    changes = {}
    check_within("--lateral-lift", lateral_lift, 0, MAX_LATERAL_LIFT, unit=" rad of HFE")
    try:
        scales = parse_scales(reward or [])
        cfg = with_reward_scales(cfg, scales)
        if hidden_dims is not None:
            changes["hidden_dims"] = parse_widths(hidden_dims)
        if lateral_lift is not None:
            cfg = with_overrides(cfg, gait_lateral_lift=lateral_lift)
        cfg = with_terrain_shares(with_lateral_share(cfg, lateral_share), flat_share,
                                  stairs_share, steps_share)
        if told_friction is not None:
            cfg = with_overrides(cfg, actor_told_friction=parse_friction(told_friction))
    except ValueError as err:
        fail(str(err))
    if desired_kl is not None and desired_kl <= 0.0:
        fail(f"--desired-kl {desired_kl}: expected a positive KL target")
    if std_scale is not None and new_stage_from is None:
        fail("--std-scale: only a new stage (--new-stage-from) rescales its action std")
    check_within("--std-scale", std_scale, 0, 3, above_low=True, noun="a factor")
    changes |= given(iterations=iterations, num_learning_epochs=learning_epochs,
                     desired_kl=desired_kl, stage_std_scale=std_scale,
                     hold_std=True if hold_std else None)
    cfg = replace(cfg, **changes)
    try:
        summary = train_teacher(cfg, run_dir or RUNS / "llc_teacher", out, resume=not fresh,
                                widen_from=widen_from, new_stage_from=new_stage_from,
                                given=given_settings(scales, lateral_share)
                                | ({"actor_told_friction"} if told_friction else set()))
    except (CheckpointError, ValueError) as err:
        fail(str(err))
    emit(summary, as_json)


@train_app.command("llc-student")
def llc_student(iterations: Iterations = None, num_envs: Envs = 512, max_hours: Hours = 2.0,
                run_dir: RunDir = None, out: Out = None, fresh: Fresh = False,
                teacher: Annotated[Path | None, typer.Option(help="Teacher checkpoint.")] = None,
                flat_teacher: Annotated[Path | None, typer.Option(
                    "--flat-teacher", help="Labels on flat ground from this teacher checkpoint "
                    "(same layout as --teacher), the teacher's elsewhere.")] = None,
                stairs_teacher: Annotated[Path | None, typer.Option(
                    "--stairs-teacher", help="Labels over the stairs tiles from this teacher "
                    "checkpoint (same layout as --teacher), also on their treads.")] = None,
                steps_teacher: Annotated[Path | None, typer.Option(
                    "--steps-teacher", help="Labels over the step tiles from this teacher "
                    "checkpoint (same layout as --teacher) where the wheel rings read an "
                    "edge, not on the tiles' flat ground.")] = None,
                new_stage_from: Annotated[Path | None, typer.Option(
                    "--new-stage-from", help="Start a new stage (its own wall-clock budget) "
                    "from this student checkpoint: its training state, or its weights with a "
                    "fresh optimizer where none is beside it.")] = None,
                learning_rate: Annotated[float | None, typer.Option(
                    "--learning-rate", help="Adam's rate, also for a resumed run (default "
                    "1e-3).")] = None,
                learning_epochs: LearningEpochs = None,
                rollout_std: Annotated[float | None, typer.Option(
                    "--rollout-std", help="Std of the noise on the student's actions in the "
                    "DAgger rollouts, also for a resumed run (default 0.05).")] = None,
                reconstruction_weight: Annotated[float | None, typer.Option(
                    "--reconstruction-weight", help="Weight of a second loss, the GRU state's "
                    "reconstruction of the teacher's privileged terms (default 0: the actions "
                    "alone).")] = None,
                reconstruct: Annotated[str | None, typer.Option(
                    "--reconstruct", help="The privileged terms the GRU state reconstructs, "
                    "comma-separated (default actuator_friction,ground_friction,"
                    "linear_velocity,wheel_contacts).")] = None,
                fall_weight: Annotated[float | None, typer.Option(
                    "--fall-weight", help="Extra weight of a robot's samples before its own "
                    "falls in the action loss (default 0: every sample alike).")] = None,
                fall_horizon: Annotated[float | None, typer.Option(
                    "--fall-horizon", help="Seconds before a fall that --fall-weight weighs "
                    "(default 0.5; the look-ahead ends with the rollout, 0.48 s).")] = None,
                teacher_driven_share: Annotated[float | None, typer.Option(
                    "--teacher-driven-share", help="Share of the robots that step with the "
                    "teacher's actions, their states still labelled for the student (default "
                    "0: the student drives every robot).")] = None,
                posture_anchor: Annotated[float | None, typer.Option(
                    "--posture-anchor", help="Share of the offset of the student-driven "
                    "robots' flat-ground leg labels from the teacher-driven robots' at the same "
                    "command taken off them, pulling the student's posture to the teacher's "
                    "(default 0: off; needs --teacher-driven-share).")] = None,
                lateral_share: LateralShare = None,
                flat_share: FlatShare = None,
                stairs_share: StairsShare = None,
                steps_share: StepsShare = None,
                as_json: JsonOption = False) -> None:
    """GRU student distilled from the teacher with DAgger on noisy observations."""
    from policies.checkpoints import CheckpointError
    from policies.llc.train import StudentTrainConfig, train_student

    cfg = with_env_options(StudentTrainConfig(max_wall_s=max_hours * 3600), num_envs, lateral_share,
                           flat_share, stairs_share, steps_share)
    check_within("--rollout-std", rollout_std, 0, 1, above_low=True, noun="a std")
    check_within("--reconstruction-weight", reconstruction_weight, 0, 10)
    check_within("--fall-weight", fall_weight, 0, 100)
    check_within("--fall-horizon", fall_horizon, 0.02, 10, unit=" s")
    check_within("--teacher-driven-share", teacher_driven_share, 0, 0.9)
    check_within("--posture-anchor", posture_anchor, 0, 1)
    changes = given(iterations=iterations, teacher_checkpoint=path_text(teacher),
                    flat_teacher_checkpoint=path_text(flat_teacher),
                    stairs_teacher_checkpoint=path_text(stairs_teacher),
                    steps_teacher_checkpoint=path_text(steps_teacher),
                    learning_rate=learning_rate, num_learning_epochs=learning_epochs,
                    rollout_std=rollout_std, reconstruction_weight=reconstruction_weight,
                    fall_weight=fall_weight, fall_horizon_s=fall_horizon,
                    teacher_driven_share=teacher_driven_share, posture_anchor=posture_anchor)
    if changes.get("posture_anchor", 0) > 0 and changes.get("teacher_driven_share", 0) <= 0:
        fail("--posture-anchor needs --teacher-driven-share above 0: the teacher-driven "
             "robots' flat ground shows the posture it anchors to")
    if reconstruct is not None:
        from policies.llc.belief import reconstruction_columns
        terms = tuple(t.strip() for t in reconstruct.split(",") if t.strip())
        try:
            reconstruction_columns(cfg.env.far_scan, terms)
        except ValueError as err:
            fail(f"--reconstruct {reconstruct}: {err}")
        changes["reconstruction_terms"] = terms
    if changes:
        cfg = replace(cfg, **changes)
    try:
        summary = train_student(cfg, run_dir or RUNS / "llc_student", out, resume=not fresh,
                                new_stage_from=new_stage_from,
                                given=given_settings({}, lateral_share))
    except CheckpointError as err:
        fail(str(err))
    emit(summary, as_json)


@train_app.command("llc-finetune")
def llc_finetune(student: Annotated[Path, typer.Argument(help="Student checkpoint to train on.")],
                 iterations: Iterations = None, num_envs: Envs = 512, max_hours: Hours = 2.0,
                 run_dir: RunDir = None, out: Out = None, fresh: Fresh = False,
                 critic_teacher: Annotated[Path | None, typer.Option(
                     "--critic-teacher", help="PPO teacher whose critic (its training state) "
                     "and reward scales the stage takes (default the committed teacher).")] = None,
                 learning_rate: Annotated[float | None, typer.Option(
                     "--learning-rate", help="Adam's first rate; PPO's adaptive schedule "
                     "moves it (default 1e-4).")] = None,
                 learning_epochs: LearningEpochs = None,
                 std_scale: Annotated[float | None, typer.Option(
                     "--std-scale", help="Action std: the teacher's held std times this "
                     "(above 0, at most 2; default 1).")] = None,
                 lateral_share: LateralShare = None,
                 flat_share: FlatShare = None,
                 stairs_share: StairsShare = None,
                 steps_share: StepsShare = None,
                 as_json: JsonOption = False) -> None:
    """PPO on the distilled student, on its own noisy observations, with the teacher's critic."""
    from policies.checkpoints import CheckpointError
    from policies.llc.finetune import FinetuneConfig, finetune_student

    cfg = with_env_options(FinetuneConfig(max_wall_s=max_hours * 3600), num_envs, lateral_share,
                           flat_share, stairs_share, steps_share)
    check_within("--learning-rate", learning_rate, 0, 1e-2, above_low=True)
    check_within("--std-scale", std_scale, 0, 2, above_low=True, noun="a factor")
    changes = given(iterations=iterations,
                    critic_teacher_checkpoint=path_text(critic_teacher),
                    learning_rate=learning_rate, num_learning_epochs=learning_epochs,
                    std_scale=std_scale)
    if changes:
        cfg = replace(cfg, **changes)
    out = out or RUNS / "llc_finetune" / "llc_student.pt"
    if out.resolve() == student.resolve():
        fail(f"--out {out}: the stage starts from it; write the result elsewhere")
    try:
        summary = finetune_student(cfg, student, run_dir or RUNS / "llc_finetune", out,
                                   resume=not fresh, given=given_settings({}, lateral_share))
    except CheckpointError as err:
        fail(str(err))
    emit(summary, as_json)


@train_app.command("llc-pick")
def llc_pick(run_dir: Annotated[Path, typer.Argument(
                 help="Folder of a teacher or student training run (its model_N.pt).")],
             iteration: Annotated[int, typer.Option(
                 "--iteration", help="N of the run's model_N.pt to export.")],
             like: Annotated[Path, typer.Option(
                 "--like", help="The run's exported checkpoint (its --out): architecture, "
                 "layout and metadata.")],
             out: Annotated[Path, typer.Option(
                 "--out", help="Where to write the picked checkpoint (not --like).")],
             as_json: JsonOption = False) -> None:
    """One of a run's saved checkpoints as a policy checkpoint (with its training state)."""
    from policies.checkpoints import CheckpointError
    from policies.llc.pick import pick_checkpoint

    try:
        emit(pick_checkpoint(run_dir, iteration, like, out), as_json)
    except (CheckpointError, ValueError) as err:
        fail(str(err))


@train_app.command("llc-tell")
def llc_tell(teacher: Annotated[Path, typer.Argument(help="Teacher checkpoint.")],
             c1: Annotated[float, typer.Option("--c1", help="Joint friction C1 it is told, "
                                               "Nms/rad (randomized 0-0.2).")],
             c2: Annotated[float, typer.Option("--c2", help="Stick friction C2 it is told, Nm "
                                               "(randomized 0-0.6).")],
             out: Annotated[Path, typer.Option("--out", help="Where to write the told "
                                               "teacher (not the teacher).")],
             as_json: JsonOption = False) -> None:
    """A teacher told one joint friction for every robot: a behaviour a student can imitate."""
    from policies.checkpoints import CheckpointError
    from policies.llc.told import tell_joint_friction

    try:
        emit(tell_joint_friction(teacher, c1, c2, out), as_json)
    except (CheckpointError, ValueError) as err:
        fail(str(err))
