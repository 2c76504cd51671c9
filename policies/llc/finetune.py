"""`citynav train llc-finetune`: PPO on the distilled GRU student, on its own noisy observations.

Why: DAgger labels the student's states with a teacher that PPO trained at a small held
noise, so the teacher has seen little of the states the student's own errors lead to. Half
of the committed student's falls are its own, with its label error rising tenfold in the
half second before (thirty-eighth sitting, docs/llc.md). PPO on the student's own rollouts
maximizes the reward the teacher was trained on, on exactly those states.

The actor is the student (GRU, student observations) and the critic is the PPO teacher's
(MLP on the privileged teacher observations, an asymmetric actor-critic), loaded from the
teacher's training state, so the advantages are informed from the first iteration instead
of a fresh critic's noise upsetting a policy that already walks. The action std is the
teacher's held std (times a scale), not learned: PPO's noise is what its stages drift to
(twenty-ninth sitting), and at the teacher's held std they did not.
"""

import logging
from dataclasses import asdict, dataclass, field
from pathlib import Path

import torch
from rsl_rl.runners import OnPolicyRunner

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.config import LLCEnvConfig
from policies.llc.env import LLCEnv
from policies.llc.train import (
    STAGE_BUDGET_S,
    StudentTrainConfig,
    checkpoint_metadata,
    command_line,
    earlier_stages,
    latest_run_checkpoint,
    model_kwargs,
    ppo_algorithm,
    set_aside_earlier_run,
    student_architecture,
    student_weights,
    train_in_chunks,
    training_state_path,
    with_policy_layout_of,
    with_settings_kept_from,
)

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class FinetuneConfig:
    iterations: int = 10000
    max_wall_s: float = 2 * 3600.0  # this sitting
    stage_budget_s: float = STAGE_BUDGET_S
    # the teacher's PPO settings (TeacherTrainConfig), but no symmetry augmentation, which
    # rsl-rl does not do for recurrent models
    num_steps_per_env: int = 48
    save_interval: int = 10
    # Adam's first rate; PPO's adaptive schedule moves it to hold the KL target
    learning_rate: float = 1e-4
    num_learning_epochs: int = 3
    num_mini_batches: int = 4
    gamma: float = 0.99
    lam: float = 0.95
    clip_param: float = 0.2
    desired_kl: float = 0.01
    # the action std: the critic's teacher's held std per action, times this
    std_scale: float = 1.0
    # the PPO teacher whose critic (from its training state) and reward scales the stage takes
    critic_teacher_checkpoint: str = str(CHECKPOINT_DIR / "llc_teacher.pt")
    stagger_episode_starts: bool = True
    env: LLCEnvConfig = field(default_factory=LLCEnvConfig)


def finetune_runner_cfg(cfg: FinetuneConfig, actor_arch: dict, critic_arch: dict) -> dict:
    critic = {"class_name": "MLPModel", **model_kwargs({**critic_arch, "distribution": None})}
    return {
        "num_steps_per_env": cfg.num_steps_per_env, "save_interval": cfg.save_interval,
        "obs_groups": {"actor": ["student"], "critic": ["teacher"]},
        "actor": {"class_name": "RNNModel", **model_kwargs(actor_arch)}, "critic": critic,
        # the std is held, so an entropy bonus would have nothing to move
        "algorithm": ppo_algorithm(cfg, entropy_coef=0.0),
        "logger": "tensorboard", "check_for_nan": True}


def critic_of(teacher: Path) -> tuple[dict, dict, torch.Tensor]:
    """(critic weights, teacher architecture, teacher action std) of a PPO teacher checkpoint,
    from the training state beside it."""
    state_path = training_state_path(teacher)
    if not state_path.is_file():
        raise CheckpointError(f"{teacher}: its critic is in {state_path.name}, which is not "
                              f"beside it (a told teacher has none: give the PPO teacher)")
    checkpoint = load_checkpoint(teacher, layout.expected_signature)
    state = torch.load(state_path, map_location="cpu", weights_only=True)
    if "critic_state_dict" not in state:
        raise CheckpointError(f"{state_path}: not a PPO training state (no critic)")
    return (state["critic_state_dict"], checkpoint["architecture"],
            checkpoint["state_dict"]["distribution.std_param"])


def finetune_student(cfg: FinetuneConfig, source: Path, run_dir: Path, out: Path,
                     resume: bool = True, given: frozenset[str] | None = None) -> dict:
    """PPO on the student checkpoint `source`, a new stage (its own wall-clock budget) that
    counts on from its iterations; a run folder with checkpoints of its own resumes them."""
    torch.set_num_threads(1)
    teacher = Path(cfg.critic_teacher_checkpoint)
    critic, critic_arch, teacher_std = critic_of(teacher)
    teacher_meta = checkpoint_metadata(teacher)
    # the teacher's gait prior and its reward scales and sideways share (unless given)
    cfg = with_settings_kept_from(with_policy_layout_of(cfg, teacher_meta.get("layout", {})),
                                  teacher_meta.get("config", {}), given)
    weights, iterations = student_weights(source, cfg.env.far_scan)
    if not resume:
        set_aside_earlier_run(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    std = teacher_std * cfg.std_scale
    actor_arch = student_architecture(StudentTrainConfig(env=cfg.env))
    actor_arch["distribution"] = {"class_name": "GaussianDistribution",
                                  "init_std": float(std.mean()), "learn_std": False}
    env = LLCEnv(cfg.env)
    runner = OnPolicyRunner(env, finetune_runner_cfg(cfg, actor_arch, critic_arch),
                            log_dir=str(run_dir))
    seed = None
    if latest_run_checkpoint(run_dir) is None or not resume:
        seed = (run_dir / f"seed_{source.stem}.pt", source)
        _write_seed(runner, seed[0], weights, critic, std, iterations, teacher_meta)
    stages = earlier_stages(source)

    def export(r, progress):
        save_checkpoint(out, r.alg.get_policy().state_dict(), actor_arch,
                        layout.layout_signature(cfg.env.gait_lateral_lift, cfg.env.far_scan),
                        {"kind": "llc_student", "command": command_line(),
                         "config": asdict(cfg), "finetuned_from": str(source),
                         "teacher": checkpoint_metadata(source).get("teacher"),
                         "critic_teacher": str(teacher), **progress,
                         "earlier_stages": stages})

    # the source's env-steps were taken at DAgger's 24 steps an iteration, these at PPO's
    counted_from = (iterations, int(checkpoint_metadata(source).get("env_steps", 0)))
    return train_in_chunks(runner, cfg, run_dir, out, export, resume, seed,
                           seed_starts_a_stage=True, counted_from=counted_from)


def _write_seed(runner, path: Path, weights: dict, critic: dict, std: torch.Tensor,
                iterations: int, teacher_meta: dict) -> None:
    """The stage's first training state: the student's weights at the held std, the teacher's
    critic, a fresh optimizer, and the teacher's curricula (its open terrain levels and
    command ranges, which the student was distilled on)."""
    try:
        runner.alg.actor.load_state_dict({**weights, "distribution.std_param": std},
                                         strict=True)
        runner.alg.critic.load_state_dict(critic, strict=True)
    except RuntimeError as err:
        raise CheckpointError(f"the student or the critic does not fit this stage's "
                              f"architecture: {err}") from err
    runner.current_learning_iteration = iterations - 1  # rsl-rl's: the last iteration done
    curriculum = teacher_meta.get("curriculum")
    runner.save(str(path), infos={"curriculum": curriculum} if curriculum else None)
    log.info("a PPO stage of the student at iteration %d, action std %.3f-%.3f",
             iterations, float(std.min()), float(std.max()))

