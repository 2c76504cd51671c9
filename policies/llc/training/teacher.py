"""PPO on the privileged teacher (rsl-rl-lib's OnPolicyRunner): one stage of the recipe."""

import logging
from dataclasses import asdict
from pathlib import Path

import torch
from rsl_rl.runners import OnPolicyRunner

from policies.checkpoints import CheckpointError, save_checkpoint
from policies.llc import layout
from policies.llc.policy import model_kwargs
from policies.llc.training.env import LLCEnv
from policies.llc.training.recipe import TeacherConfig
from policies.llc.training.runs import (
    RECIPE,
    checkpoint_metadata,
    command_line,
    latest_run_checkpoint,
    lineage,
    run_record,
    set_aside_earlier_run,
    train_in_chunks,
    training_state_path,
)
from policies.llc.training.symmetry import log_mirror_error_cheaply
from policies.llc.training.told import TOLD_TEACHER_GROUP, told_actor_weights

log = logging.getLogger(__name__)

# Scale of a fresh teacher's output layer (CleanRL's 0.01 policy-head init): its actions
# start within a few hundredths of zero, so PPO begins at the feed-forward prior. With
# PyTorch's default init the first actions were random residuals on top of it.
OUTPUT_LAYER_GAIN = 0.01


def teacher_architecture(cfg: TeacherConfig) -> dict:
    return {"class": "MLPModel", "obs_group": "teacher", "obs_dim": layout.obs_dim("teacher"),
            "output_dim": layout.NUM_ACTIONS, "hidden_dims": list(cfg.hidden_dims),
            "activation": "elu", "obs_normalization": True,
            "distribution": {"class_name": "GaussianDistribution", "init_std": cfg.init_std}}


def actor_group(cfg: TeacherConfig) -> str:
    """The observation group the teacher's actor reads: its own, or told one joint friction
    (the critic reads the teacher's own in either case)."""
    return "teacher" if cfg.env.actor_told_friction is None else TOLD_TEACHER_GROUP


def ppo_algorithm(cfg: TeacherConfig) -> dict:
    """rsl-rl's PPO settings from a teacher config."""
    return {"class_name": "PPO", "learning_rate": cfg.learning_rate,
            "num_learning_epochs": cfg.num_learning_epochs,
            "num_mini_batches": cfg.num_mini_batches, "gamma": cfg.gamma, "lam": cfg.lam,
            "clip_param": cfg.clip_param, "entropy_coef": cfg.entropy_coef,
            "desired_kl": cfg.desired_kl, "schedule": "adaptive", "max_grad_norm": 1.0}


def teacher_runner_cfg(cfg: TeacherConfig) -> dict:
    arch = teacher_architecture(cfg)
    critic = {"class_name": "MLPModel", **model_kwargs({**arch, "distribution": None})}
    symmetry = {"data_augmentation_func": "policies.llc.training.symmetry:augment",
                "use_data_augmentation": True}
    return {
        "num_steps_per_env": cfg.num_steps_per_env, "save_interval": cfg.save_interval,
        "obs_groups": {"actor": [actor_group(cfg)], "critic": ["teacher"]},
        "actor": {"class_name": "MLPModel", **model_kwargs(arch)}, "critic": critic,
        "algorithm": {**ppo_algorithm(cfg),
                      "symmetry_cfg": symmetry if cfg.symmetry_augmentation else None},
        "logger": "tensorboard", "check_for_nan": True}


def start_at_prior(actor: torch.nn.Module) -> None:
    """Shrink the actor's output layer so that its mean actions start near zero."""
    last = actor.mlp[-1]
    with torch.no_grad():
        last.weight.mul_(OUTPUT_LAYER_GAIN)
        last.bias.zero_()


def scale_action_std(actor: torch.nn.Module, factor: float) -> None:
    """Multiply the Gaussian action std of an rsl-rl actor (its scalar std parameters)."""
    if factor == 1.0:
        return
    with torch.no_grad():
        actor.distribution.std_param.mul_(factor)


def train_teacher(cfg: TeacherConfig, run_dir: Path, out: Path, source: Path | None = None,
                  stage: str = "", max_wall_s: float | None = None,
                  fresh: bool = False) -> dict:
    """One teacher stage: PPO in `run_dir`, exported to `out`. A stage with nothing of its
    own to resume from starts from `source` (a teacher checkpoint and the training state
    beside it: policy, critic, optimizer, curricula), its action std scaled by
    `cfg.stage_std_scale`, or, without a source, fresh on the feed-forward prior. `fresh`
    sets the stage's earlier run aside first."""
    torch.set_num_threads(1)  # both cores step MuJoCo; torch on one thread avoids a 25x slowdown
    if fresh:
        set_aside_earlier_run(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    own = latest_run_checkpoint(run_dir) is not None
    seed, stages, start_env_steps = None, [], 0
    if source is not None and not own:
        seed = training_state_path(source)
        if not seed.is_file():
            raise CheckpointError(f"{source}: a stage starts from its training state "
                                  f"{seed.name}, which is not there")
        stages, start_env_steps = lineage(source), checkpoint_metadata(source).get("env_steps", 0)
    elif own:
        stages = run_record(run_dir).get("earlier_stages", [])
    env = LLCEnv(cfg.env)
    runner = OnPolicyRunner(env, teacher_runner_cfg(cfg), log_dir=str(run_dir))
    log_mirror_error_cheaply(runner.alg.symmetry)
    # loading a state copies into the parameter and keeps it held
    runner.alg.get_policy().distribution.std_param.requires_grad_(not cfg.hold_std)
    if seed is None and not own:
        start_at_prior(runner.alg.get_policy())
    arch = teacher_architecture(cfg)

    def after_load(r, resumed: bool) -> None:
        if not resumed:  # the new stage's start: a later resume keeps the scaled std
            scale_action_std(r.alg.get_policy(), cfg.stage_std_scale)

    def export(r, progress: dict) -> None:
        weights = told_actor_weights(r.alg.get_policy().state_dict(),
                                     cfg.env.actor_told_friction)
        save_checkpoint(out, weights, arch, layout.layout_signature(cfg.env.gait_lateral_lift),
                        {"kind": "llc_teacher", "stage": stage, "recipe": RECIPE,
                         "command": command_line(), "config": asdict(cfg),
                         "curriculum": env.curriculum_state(), **progress,
                         "earlier_stages": stages})

    return train_in_chunks(runner, cfg, run_dir, out, export, stage, seed, after_load,
                           start_env_steps, max_wall_s)
