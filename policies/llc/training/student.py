"""DAgger on the GRU student (rsl-rl-lib's DistillationRunner): one stage of the recipe."""

import logging
from dataclasses import asdict, replace
from pathlib import Path

import torch
from rsl_rl.runners import DistillationRunner

from policies.checkpoints import CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.policy import model_kwargs
from policies.llc.training.env import STAIRS_COLUMNS, LLCEnv
from policies.llc.training.labellers import (
    check_fits_teacher,
    install_second_teacher,
    over_tiles,
)
from policies.llc.training.recipe import StudentConfig
from policies.llc.training.runs import (
    RECIPE,
    checkpoint_metadata,
    command_line,
    latest_run_checkpoint,
    lineage,
    repo_path,
    run_record,
    set_aside_earlier_run,
    train_in_chunks,
    training_state_path,
)

log = logging.getLogger(__name__)


def student_architecture(cfg: StudentConfig) -> dict:
    return {"class": "RNNModel", "obs_group": "student", "obs_dim": layout.obs_dim("student"),
            "output_dim": layout.NUM_ACTIONS, "hidden_dims": list(cfg.hidden_dims),
            "activation": "elu", "obs_normalization": True, "rnn_type": "gru",
            "rnn_hidden_dim": cfg.rnn_hidden_dim, "rnn_num_layers": 1,
            # DAgger rollouts sample around the student's output with a small fixed std;
            # inference uses the deterministic output.
            "distribution": {"class_name": "GaussianDistribution", "init_std": cfg.rollout_std,
                             "learn_std": False}}


def student_runner_cfg(cfg: StudentConfig, teacher_arch: dict) -> dict:
    arch = student_architecture(cfg)
    algorithm = {"class_name": "Distillation", "learning_rate": cfg.learning_rate,
                 "gradient_length": cfg.gradient_length,
                 "num_learning_epochs": cfg.num_learning_epochs, "loss_type": "mse"}
    if cfg.teacher_driven_share > 0:
        algorithm.update(class_name="policies.llc.training.distillation:StudentDistillation",
                         teacher_driven_share=cfg.teacher_driven_share)
    return {
        "num_steps_per_env": cfg.num_steps_per_env, "save_interval": cfg.save_interval,
        "obs_groups": {"student": ["student"], "teacher": ["teacher"]},
        "student": {"class_name": "RNNModel", **model_kwargs(arch)},
        "teacher": {"class_name": "MLPModel", **model_kwargs(teacher_arch)},
        "algorithm": algorithm, "logger": "tensorboard", "check_for_nan": True}


def set_rollout_std(student: torch.nn.Module, std: float) -> None:
    """Set the fixed std of a student's rollout noise (loaded weights carry their own)."""
    with torch.no_grad():
        student.distribution.std_param.fill_(std)


def train_student(cfg: StudentConfig, run_dir: Path, out: Path, teacher: Path,
                  stairs_teacher: Path | None = None, source: Path | None = None,
                  stage: str = "", max_wall_s: float | None = None,
                  fresh: bool = False) -> dict:
    """One student stage: DAgger in `run_dir` on the labels of `teacher` (and of
    `stairs_teacher` over the stairs tiles), exported to `out`. A stage with nothing of its
    own to resume from starts from `source` (a student checkpoint and its training state)
    or, without one, fresh on its teacher's curricula. The student acts through its
    teacher's gait prior."""
    torch.set_num_threads(1)
    labeller = load_checkpoint(teacher, layout.expected_signature)
    stairs = None
    if stairs_teacher is not None:  # checked before the run folder is touched
        stairs = load_checkpoint(stairs_teacher, layout.expected_signature)
        check_fits_teacher(stairs, labeller, stairs_teacher)
    cfg = replace(cfg, env=replace(
        cfg.env, gait_lateral_lift=layout.policy_lateral_lift(labeller["layout"])))
    if fresh:
        set_aside_earlier_run(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    own = latest_run_checkpoint(run_dir) is not None
    seed, stages, start_env_steps = None, [], 0
    if source is not None and not own:
        kind = checkpoint_metadata(source).get("kind")
        seed = training_state_path(source)
        if kind != "llc_student" or not seed.is_file():
            raise CheckpointError(f"{source}: a student stage starts from a student "
                                  f"checkpoint (this one is {kind!r}) and its {seed.name}")
        stages, start_env_steps = lineage(source), checkpoint_metadata(source).get("env_steps", 0)
    elif own:
        stages = run_record(run_dir).get("earlier_stages", [])
    env = LLCEnv(cfg.env)
    runner = DistillationRunner(env, student_runner_cfg(cfg, labeller["architecture"]),
                                log_dir=str(run_dir))
    if seed is None and not own:
        runner.alg.load({"actor_state_dict": labeller["state_dict"]}, None, strict=True)
        # distil on what the teacher was trained on at the end: its open terrain levels and
        # command ranges, not flat ground and half-range commands
        curriculum = checkpoint_metadata(teacher).get("curriculum")
        if curriculum is not None:
            env.load_curriculum_state(curriculum)
    teacher_iterations = checkpoint_metadata(teacher).get("iterations")
    split = None
    if stairs is not None:
        split = install_second_teacher(runner.alg, stairs, stairs_teacher,
                                       over_tiles(env, STAIRS_COLUMNS))
    arch = student_architecture(cfg)

    def after_load(r, resumed: bool) -> None:
        # a training state holds the teacher it was distilled from; the stage learns from its
        # own, at its own learning rate and rollout noise
        r.alg.load({"actor_state_dict": labeller["state_dict"]}, None, strict=True)
        for group in r.alg.optimizer.param_groups:
            group["lr"] = cfg.learning_rate
        r.alg.learning_rate = cfg.learning_rate
        set_rollout_std(r.alg.get_policy(), cfg.rollout_std)

    def export(r, progress: dict) -> None:
        if split is not None:
            log.info("labels from the stairs teacher since the last export: %.1f %%",
                     100 * split.take_other_share())
        labellers = {"teacher": repo_path(teacher), "teacher_iterations": teacher_iterations}
        if stairs_teacher is not None:
            labellers["stairs_teacher"] = repo_path(stairs_teacher)
        save_checkpoint(out, r.alg.get_policy().state_dict(), arch,
                        layout.layout_signature(cfg.env.gait_lateral_lift),
                        {"kind": "llc_student", "stage": stage, "recipe": RECIPE,
                         "command": command_line(), "config": asdict(cfg), **labellers,
                         **progress,
                         "earlier_stages": stages})

    return train_in_chunks(runner, cfg, run_dir, out, export, stage, seed, after_load,
                           start_env_steps, max_wall_s,
                           run_info={"teacher_iterations": teacher_iterations})
