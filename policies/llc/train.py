"""Training of the LLC: the privileged teacher with PPO, then the GRU student by DAgger
distillation (rsl-rl-lib PPO and Distillation). Progress goes to the log; checkpoints are
saved periodically in the run folder, training resumes from the last one, and the policy is
exported to `policies/checkpoints/` with its metadata after every chunk of iterations.
"""

import glob
import json
import logging
import os
import re
import shlex
import sys
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import torch
from rsl_rl.runners import DistillationRunner, OnPolicyRunner

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.belief import RECONSTRUCTED_TERMS, reconstruction_columns
from policies.llc.config import LLCEnvConfig, known_reward_scales, reward_term_names
from policies.llc.env import STAIRS_COLUMNS, STEP_COLUMNS, LLCEnv
from policies.llc.posture import command_columns, height_columns
from policies.llc.symmetry import log_mirror_error_cheaply
from policies.llc.told import told_actor_weights
from sim.robot import constants as rc

log = logging.getLogger(__name__)

# The limit on a training stage (teacher or student), summed over its sittings.
STAGE_BUDGET_S = 2 * 3600.0


@dataclass(frozen=True)
class TeacherTrainConfig:
    iterations: int = 2000
    max_wall_s: float = 2 * 3600.0  # this sitting
    stage_budget_s: float = STAGE_BUDGET_S  # all sittings of the run together
    # 48 steps x 512 robots = 24.6k samples per update (4 minibatches of 6k): with fewer,
    # the minibatch gradients were so noisy that the adaptive schedule drove the learning
    # rate down to 5e-5 to hold the KL target.
    num_steps_per_env: int = 48
    save_interval: int = 10
    hidden_dims: tuple[int, ...] = (512, 256, 128)
    init_std: float = 0.3
    learning_rate: float = 1e-3
    # the paper's table has 4; the committed teacher was trained with 5 (a fresh run with 4
    # and the power term, tenth sitting, iterated at 9.4 s instead of 10.4 s)
    num_learning_epochs: int = 5
    num_mini_batches: int = 4
    gamma: float = 0.99
    lam: float = 0.95
    clip_param: float = 0.2
    entropy_coef: float = 0.001
    desired_kl: float = 0.01
    # A new stage's exploration noise as a share of its source's action std (1: unchanged).
    # PPO improves the policy with that noise on: at the twenty-fifth teacher's std (0.17-0.22
    # of a leg action, 0.3 of a wheel action) a 1.5 m/s flat cruise earns 3.07 a step against
    # 5.77 without the noise, and a mean that drives 8 % too fast earns more with it (3.14)
    # though less without (5.53). At half the std the first mean is the better (4.98 against
    # 4.89). `bench llc-run --noise`, twenty-ninth sitting, docs/llc.md.
    stage_std_scale: float = 1.0
    # Hold the action std where the run has it (no gradient, no entropy push). At half the
    # std the sixteenth stage's std grew back 0.12 -> 0.13 in 190 iterations and its drift
    # came back with it (twenty-ninth sitting); held at 0.13 it drifted too. Held at 0.08
    # (0.6 of the source's) the seventeenth stage did not: cruise COT 0.102 -> 0.096 in 170
    # iterations (thirtieth sitting, `candidates/thirtieth`).
    hold_std: bool = False
    # Left-right mirrored copies of every mini-batch (policies/llc/symmetry.py), since the
    # sixth sitting: the teachers so far turned one way better than the other (0.73 / 0.70
    # rad/s yaw error for +1 / -1) and never learned to step sideways either way.
    symmetry_augmentation: bool = True
    # The first chunk of each sitting starts every robot's episode at a random length
    # (rsl-rl's init_at_random_ep_len): a sitting resets all robots at once, and without it
    # its first ~20 iterations (one 10 s episode) held only the first seconds of episodes.
    stagger_episode_starts: bool = True
    env: LLCEnvConfig = field(default_factory=LLCEnvConfig)


@dataclass(frozen=True)
class StudentTrainConfig:
    iterations: int = 500
    max_wall_s: float = 2 * 3600.0  # this sitting
    stage_budget_s: float = STAGE_BUDGET_S  # all sittings of the run together
    num_steps_per_env: int = 24
    save_interval: int = 20
    rnn_hidden_dim: int = 256
    hidden_dims: tuple[int, ...] = (256, 128)
    # also the rate of a resumed run (its saved optimizer state carries the earlier rate)
    learning_rate: float = 1e-3
    # rsl-rl's Distillation steps Adam once per gradient_length steps of each epoch: with
    # 24-step rollouts, one step per iteration (0.7 s of a ~10 s iteration here)
    gradient_length: int = 24
    num_learning_epochs: int = 1
    # std of the Gaussian noise on the student's actions in DAgger rollouts (DART: wider
    # noise shows the teacher states off the student's path to label); also for a resumed run
    rollout_std: float = 0.05
    # weight of the belief decoder's loss (policies/llc/belief.py): the GRU state also
    # reconstructs the teacher's privileged terms; 0 is the paper's loss, the actions alone
    reconstruction_weight: float = 0.0
    # ... and the privileged terms it reconstructs (policies/llc/belief.py)
    reconstruction_terms: tuple[str, ...] = RECONSTRUCTED_TERMS
    reconstruction_learning_rate: float = 3e-3  # the decoder's Adam
    # extra weight of a robot's samples in the last fall_horizon_s before its own fall
    # (policies/llc/distillation.py); 0 is the paper's loss, every sample alike
    fall_weight: float = 0.0
    fall_horizon_s: float = 0.5
    # share of the robots that step with the teacher's actions, still labelled for the
    # student (policies/llc/distillation.py); 0 is the paper's DAgger, the student drives all
    teacher_driven_share: float = 0.0
    # gain of the posture anchor (policies/llc/posture.py): that share of the flat-ground leg
    # labels' offset from the teacher-driven robots' near the same command is taken off; needs
    # teacher-driven robots
    posture_anchor: float = 0.0
    teacher_checkpoint: str = str(CHECKPOINT_DIR / "llc_teacher.pt")
    # Labels on flat ground from this teacher instead (policies/llc/two_teachers.py): one
    # that drives flat ground cheaper, the configured one labelling the rest
    flat_teacher_checkpoint: str | None = None
    # Labels over the stairs tiles from this teacher (policies/llc/two_teachers.py), also
    # where the flat-ground teacher would label their treads
    stairs_teacher_checkpoint: str | None = None
    # Labels over the step tiles from this teacher where the wheel rings read an edge; the
    # tiles' flat ground stays with the teachers above
    steps_teacher_checkpoint: str | None = None
    stagger_episode_starts: bool = True  # as in TeacherTrainConfig
    env: LLCEnvConfig = field(default_factory=LLCEnvConfig)


def teacher_architecture(cfg: TeacherTrainConfig) -> dict:
    return {"class": "MLPModel", "obs_group": "teacher",
            "obs_dim": layout.obs_dim("teacher", cfg.env.far_scan),
            "output_dim": layout.NUM_ACTIONS, "hidden_dims": list(cfg.hidden_dims),
            "activation": "elu", "obs_normalization": True,
            "distribution": {"class_name": "GaussianDistribution", "init_std": cfg.init_std}}


def student_architecture(cfg: StudentTrainConfig) -> dict:
    return {"class": "RNNModel", "obs_group": "student",
            "obs_dim": layout.obs_dim("student", cfg.env.far_scan),
            "output_dim": layout.NUM_ACTIONS, "hidden_dims": list(cfg.hidden_dims),
            "activation": "elu", "obs_normalization": True, "rnn_type": "gru",
            "rnn_hidden_dim": cfg.rnn_hidden_dim, "rnn_num_layers": 1,
            # DAgger rollouts sample around the student's output with a small fixed std;
            # inference uses the deterministic output.
            "distribution": {"class_name": "GaussianDistribution", "init_std": cfg.rollout_std,
                             "learn_std": False}}


def model_kwargs(arch: dict) -> dict:
    """Keyword arguments of the rsl-rl model class for an architecture record."""
    kw = {"hidden_dims": arch["hidden_dims"], "activation": arch["activation"],
          "obs_normalization": arch["obs_normalization"]}
    if arch.get("distribution"):
        kw["distribution_cfg"] = dict(arch["distribution"])
    if arch["class"] == "RNNModel":
        kw.update(rnn_type=arch["rnn_type"], rnn_hidden_dim=arch["rnn_hidden_dim"],
                  rnn_num_layers=arch["rnn_num_layers"])
    return kw


def teacher_runner_cfg(cfg: TeacherTrainConfig) -> dict:
    arch = teacher_architecture(cfg)
    critic = {"class_name": "MLPModel", **model_kwargs({**arch, "distribution": None})}
    return {
        "num_steps_per_env": cfg.num_steps_per_env, "save_interval": cfg.save_interval,
        "obs_groups": {"actor": [actor_group(cfg)], "critic": ["teacher"]},
        "actor": {"class_name": "MLPModel", **model_kwargs(arch)}, "critic": critic,
        "algorithm": {**ppo_algorithm(cfg, cfg.entropy_coef),
                      "symmetry_cfg": {"data_augmentation_func": "policies.llc.symmetry:augment",
                                       "use_data_augmentation": True}
                      if cfg.symmetry_augmentation else None},
        "logger": "tensorboard", "check_for_nan": True}


def actor_group(cfg: TeacherTrainConfig) -> str:
    """The observation group the teacher's actor reads: its own, or told one joint friction
    (the critic reads the teacher's own in either case)."""
    return "teacher" if cfg.env.actor_told_friction is None else layout.TOLD_TEACHER_GROUP


def ppo_algorithm(cfg, entropy_coef: float) -> dict:
    """rsl-rl's PPO settings from a train config (the teacher's, or PPO on the student)."""
    return {"class_name": "PPO", "learning_rate": cfg.learning_rate,
            "num_learning_epochs": cfg.num_learning_epochs,
            "num_mini_batches": cfg.num_mini_batches, "gamma": cfg.gamma, "lam": cfg.lam,
            "clip_param": cfg.clip_param, "entropy_coef": entropy_coef,
            "desired_kl": cfg.desired_kl, "schedule": "adaptive", "max_grad_norm": 1.0}


def student_runner_cfg(cfg: StudentTrainConfig, teacher_arch: dict) -> dict:
    arch = student_architecture(cfg)
    return {
        "num_steps_per_env": cfg.num_steps_per_env, "save_interval": cfg.save_interval,
        "obs_groups": {"student": ["student"], "teacher": ["teacher"]},
        "student": {"class_name": "RNNModel", **model_kwargs(arch)},
        "teacher": {"class_name": "MLPModel", **model_kwargs(teacher_arch)},
        "algorithm": {"class_name": "Distillation", "learning_rate": cfg.learning_rate,
                      "gradient_length": cfg.gradient_length,
                      "num_learning_epochs": cfg.num_learning_epochs, "loss_type": "mse",
                      **student_algorithm(cfg)},
        "logger": "tensorboard", "check_for_nan": True}


def student_algorithm(cfg: StudentTrainConfig) -> dict:
    """The algorithm's settings for the belief decoder, the fall weighting, the
    teacher-driven robots and the posture anchor (policies/llc/distillation.py); none,
    rsl-rl's Distillation, where all are off."""
    if cfg.reconstruction_weight <= 0 and cfg.fall_weight <= 0 and \
            cfg.teacher_driven_share <= 0 and cfg.posture_anchor <= 0:
        return {}
    decoder = {} if cfg.reconstruction_weight <= 0 else {
        "reconstruction_weight": cfg.reconstruction_weight,
        "reconstruction_columns": reconstruction_columns(cfg.env.far_scan,
                                                         tuple(cfg.reconstruction_terms)),
        "rnn_hidden_dim": cfg.rnn_hidden_dim,
        "decoder_learning_rate": cfg.reconstruction_learning_rate}
    return {"class_name": "policies.llc.distillation:StudentDistillation", **decoder,
            "fall_weight": cfg.fall_weight,
            "fall_horizon": max(1, round(cfg.fall_horizon_s / rc.LLC_DT)),
            "teacher_driven_share": cfg.teacher_driven_share,
            "posture_anchor": cfg.posture_anchor,
            "height_columns": height_columns(cfg.env.far_scan),
            "command_columns": command_columns(cfg.env.far_scan)}


def latest_run_checkpoint(run_dir: Path) -> Path | None:
    runs = glob.glob(str(run_dir / "model_*.pt"))
    return Path(max(runs, key=lambda p: int(re.findall(r"(\d+)\.pt$", p)[0]))) if runs else None


def set_aside_earlier_run(run_dir: Path) -> Path | None:
    """A fresh run must neither resume from nor mix its checkpoints with an earlier run in the
    same folder (the next resume would pick the highest-numbered one, whichever run it is
    from): the folder is renamed, nothing deleted, and the new run starts in an empty one."""
    if latest_run_checkpoint(run_dir) is None:
        return None
    aside = run_dir.with_name(f"{run_dir.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    run_dir.rename(aside)
    log.info("fresh run: the earlier run in %s is kept in %s", run_dir, aside)
    return aside


def command_line() -> str:
    return " ".join(shlex.quote(a) for a in [Path(sys.argv[0]).name, *sys.argv[1:]])


def checkpoint_metadata(checkpoint: Path) -> dict:
    meta = checkpoint.with_suffix(".json")
    return json.loads(meta.read_text()) if meta.is_file() else {}


def run_record_path(run_dir: Path) -> Path:
    """The metadata of the run folder's last export, kept in the folder itself: a sitting that
    resumes the folder with another --out still finds the sittings, stages and settings."""
    return run_dir / "export.json"


def resumed_metadata(run_dir: Path, out: Path) -> dict:
    """The metadata of what a run that goes on resumes: its run folder's last export where
    the folder has checkpoints of its own, else `out`'s (a fresh clone going on from the
    training state kept beside the committed checkpoint, or a folder from before the record)."""
    record = run_record_path(run_dir)
    if latest_run_checkpoint(run_dir) is not None and record.is_file():
        return json.loads(record.read_text())
    return checkpoint_metadata(out)


def training_state_path(out: Path) -> Path:
    """Where the full training state (policy, critic, optimizer) is kept beside a checkpoint,
    so that a later sitting on a fresh clone resumes where this one stopped."""
    return out.with_name(out.stem + "_training_state.pt")


def curriculum_path(run_dir: Path) -> Path:
    return run_dir / "curriculum.json"


def save_training_state(runner, out: Path, cfg) -> None:
    """The full runner state (rsl-rl format, with the env's curricula as its infos) and a
    metadata file saying what it is."""
    path = training_state_path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    runner.save(str(path), infos={"curriculum": runner.env.curriculum_state()})
    path.with_suffix(".json").write_text(json.dumps({
        "kind": "rsl-rl training state", "policy_checkpoint": out.name,
        "iterations_done": runner.current_learning_iteration + 1, "config": asdict(cfg),
        "resume": "citynav train ... resumes from this file when its run folder is absent"},
        indent=1, default=str) + "\n")


def iterations_within_budget(wanted: int, stage_s: float, seconds_per_iteration: float | None,
                             budget_s: float) -> int:
    """How many of the `wanted` iterations of the next chunk fit in what is left of the
    stage's wall-clock budget, at the measured rate (all of them while none is measured)."""
    if seconds_per_iteration is None or seconds_per_iteration <= 0:
        return wanted if stage_s < budget_s else 0
    return max(0, min(wanted, int((budget_s - stage_s) // seconds_per_iteration)))


def _on_all_cores(update):
    """Wrap the algorithm's update: MuJoCo is idle then, so torch may use every core; during
    rollouts it stays on one thread (oversubscribing the cores slowed the forward pass 25x)."""

    def wrapped(*args, **kwargs):
        torch.set_num_threads(os.cpu_count() or 1)
        try:
            return update(*args, **kwargs)
        finally:
            torch.set_num_threads(1)

    return wrapped


def train_in_chunks(runner, cfg, run_dir: Path, out: Path, export, resume: bool,
                    seed: tuple[Path, Path] | None = None, after_resume=None,
                    sitting: dict | None = None, seed_starts_a_stage: bool = False,
                    counted_from: tuple[int, int] = (0, 0)) -> dict:
    """Chunks of `save_interval` iterations until done or out of wall-clock; export each.
    `seed` (training state, policy checkpoint) starts a run that has nothing to resume from,
    going on with its stage or, `seed_starts_a_stage`, starting a new one (whose wall-clock
    budget starts at zero); `after_resume(runner)` runs once a saved state is loaded;
    `sitting` goes into this sitting's entry of the metadata. `counted_from` (iteration,
    env-steps) is where a stage whose iterations differ from its source's (PPO on a student
    after DAgger) starts counting env-steps at this run's rate."""
    runner.alg.update = _on_all_cores(runner.alg.update)
    latest = latest_run_checkpoint(run_dir) if resume else None
    if latest is None and seed is not None:
        latest = seed[0]
    elif latest is None and resume and training_state_path(out).is_file():
        latest = training_state_path(out)  # a fresh clone: continue the committed run
    if latest is not None:
        log.info("resuming from %s", latest)
        infos = runner.load(str(latest)) or {}
        # rsl-rl's own model_N.pt in the run folder carry no infos: the curricula of the run
        # folder are in curriculum.json, written with every export
        curriculum = infos.get("curriculum")
        if curriculum is None and curriculum_path(run_dir).is_file():
            curriculum = json.loads(curriculum_path(run_dir).read_text())
        if curriculum is not None:
            runner.env.load_curriculum_state(curriculum)
        runner.current_learning_iteration += 1
        if hasattr(runner.alg, "schedule"):  # PPO: keep the adapted learning rate, which
            # would otherwise restart at the configured one and upset the resumed policy
            runner.alg.learning_rate = runner.alg.optimizer.param_groups[0]["lr"]
        if after_resume is not None:
            after_resume(runner)
    start = time.time()
    env_steps_per_it = cfg.num_steps_per_env * cfg.env.num_envs
    from_seed = seed is not None and latest == seed[0]
    # the commands that trained what is resumed, so that the export lists every sitting
    if latest is None or (from_seed and seed_starts_a_stage):
        sittings = []
    else:
        resumed = checkpoint_metadata(seed[1]) if from_seed else resumed_metadata(run_dir, out)
        sittings = resumed.get("sittings", [])
    this_sitting = {"command": command_line(),
                    "start_iteration": runner.current_learning_iteration, **(sitting or {})}
    earlier_s = sum(x["wall_clock_s"] for x in sittings)
    done_before = runner.current_learning_iteration
    # the stage's pace so far, until this sitting has measured its own
    pace = earlier_s / done_before if sittings and done_before else None
    while runner.current_learning_iteration < cfg.iterations:
        wanted = min(cfg.save_interval, cfg.iterations - runner.current_learning_iteration)
        chunk = iterations_within_budget(wanted, earlier_s + time.time() - start, pace,
                                         cfg.stage_budget_s)
        if chunk == 0:
            log.info("stage budget reached: %.0f s of %.0f s", earlier_s + time.time() - start,
                     cfg.stage_budget_s)
            break
        chunk_start = time.time()
        first_chunk = runner.current_learning_iteration == done_before
        runner.learn(chunk, init_at_random_ep_len=cfg.stagger_episode_starts and first_chunk)
        # rsl-rl's convention: the state's iteration is the last one done, and a resumed run
        # starts at the next (the training state used to say the count and skip one)
        save_training_state(runner, out, cfg)
        runner.current_learning_iteration += 1
        pace = (time.time() - chunk_start) / chunk
        elapsed = time.time() - start
        this_sitting["wall_clock_s"] = round(elapsed)
        export(runner, {"iterations": runner.current_learning_iteration,
                        "env_steps": counted_from[1] + env_steps_per_it * (
                            runner.current_learning_iteration - counted_from[0]),
                        "wall_clock_s_this_sitting": round(elapsed),
                        "wall_clock_s": round(earlier_s + elapsed),
                        "sittings": [*sittings, this_sitting]})
        curriculum_path(run_dir).write_text(json.dumps(runner.env.curriculum_state()) + "\n")
        # atomically, as the export: a sitting cut mid-write leaves the record before it
        record = run_record_path(run_dir).with_suffix(".json.tmp")
        record.write_text(out.with_suffix(".json").read_text())
        record.replace(run_record_path(run_dir))
        log.info("iteration %d, %.0f s", runner.current_learning_iteration, elapsed)
        if elapsed > cfg.max_wall_s:
            log.info("wall-clock budget reached")
            break
    return {"iterations": runner.current_learning_iteration, "run_dir": str(run_dir)}


# Scale of a fresh teacher's output layer (CleanRL's 0.01 policy-head init): its actions
# start within a few hundredths of zero, so PPO begins at the feed-forward prior. With
# PyTorch's default init the first actions were random residuals on top of it, and in the
# fifth sitting zero action out-earned the teacher (after 380 iterations) on turning
# commands: 3.9 against 3.2 reward per step at mu 0.7, turning at 0.5 rad/s, the teacher 0.3.
# Starting on the prior did not change that: a 140-iteration probe also turned at ~0.3.
OUTPUT_LAYER_GAIN = 0.01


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


def set_rollout_std(student: torch.nn.Module, std: float) -> None:
    """Set the fixed std of a student's rollout noise (loaded weights carry their own)."""
    with torch.no_grad():
        student.distribution.std_param.fill_(std)


def widened_seed(source: Path, run_dir: Path, far_scan: bool) -> Path:
    """The training state beside the teacher checkpoint `source`, widened to the code's
    teacher layout with or without the far scan (policies/llc/widen.py; the same state where
    the layout is the same) and written into the run folder."""
    from policies.llc.widen import WidenError, widen_training_state

    state_path, old = training_state_path(source), checkpoint_metadata(source).get("layout")
    if not state_path.is_file() or old is None:
        raise CheckpointError(f"{source}: widening needs its metadata and {state_path.name}")
    if layout.far_scan_of(old) and not far_scan:
        raise CheckpointError(f"{source} observes the far scan: a stage from it must as well "
                              f"(--far-scan)")
    try:
        state = widen_training_state(torch.load(state_path, map_location="cpu",
                                                weights_only=True),
                                     old["teacher_terms"],
                                     layout.group_terms("teacher", far_scan))
    except WidenError as err:
        raise CheckpointError(f"{source}: cannot widen to this layout: {err}") from err
    seed = run_dir / f"widened_{source.stem}.pt"
    torch.save(state, seed)
    return seed


def earlier_stages(source: Path) -> list[dict]:
    """The stages that trained the teacher checkpoint `source`, its own the last: what a new
    stage started from it records."""
    meta = checkpoint_metadata(source)
    own = {"checkpoint": str(source), "code_version": meta.get("code_version"),
           "iterations": meta.get("iterations"), "env_steps": meta.get("env_steps"),
           "wall_clock_s": meta.get("wall_clock_s"),
           "lateral_lift": layout.policy_lateral_lift(meta.get("layout", {})),
           "sittings": meta.get("sittings", [])}
    return [*meta.get("earlier_stages", []), own]


def train_teacher(cfg: TeacherTrainConfig, run_dir: Path, out: Path | None = None,
                  resume: bool = True, widen_from: Path | None = None,
                  new_stage_from: Path | None = None,
                  given: frozenset[str] | None = None) -> dict:
    """PPO on the teacher. A run with nothing of its own to resume from may start from a
    teacher checkpoint's training state: `widen_from` (one of a layout with fewer
    observation terms) goes on with its stage and gait prior; `new_stage_from` starts a new
    stage, with its own wall-clock budget and cfg's gait prior, on from the source's
    iterations, curricula and optimizer. A run that goes on from a checkpoint keeps its
    reward scales and sideways share, except those in `given` (with_settings_kept_from)."""
    torch.set_num_threads(1)  # both cores step MuJoCo; torch on one thread avoids a 25x slowdown
    if widen_from is not None and new_stage_from is not None:
        raise ValueError("a run goes on from one teacher: widen_from or new_stage_from")
    if not resume:
        set_aside_earlier_run(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    out = out or CHECKPOINT_DIR / "llc_teacher.pt"
    own = latest_run_checkpoint(run_dir) is not None and resume
    source_checkpoint = widen_from if widen_from is not None else new_stage_from
    seed, stages = None, []
    if source_checkpoint is not None and own:
        log.info("the run folder has checkpoints of its own: resuming those, not %s",
                 source_checkpoint)
    elif source_checkpoint is not None:  # before building the env: a bad source fails at once
        seed = (widened_seed(Path(source_checkpoint), run_dir, cfg.env.far_scan),
                Path(source_checkpoint))
    # a run that goes on trains with the gait prior it was trained with so far
    goes_on = resume and (own or training_state_path(out).is_file())
    # the metadata of the checkpoint it goes on from
    origin = (checkpoint_metadata(seed[1]) if seed else
              resumed_metadata(run_dir, out) if goes_on else {})
    if seed is not None and new_stage_from is not None:
        stages = earlier_stages(seed[1])
    elif origin:
        # a run that goes on keeps its gait prior and height scan; a widened one (seed) the
        # scan it was widened into
        scan = cfg.env.far_scan
        cfg = with_policy_layout_of(cfg, origin.get("layout", {}))
        if seed is not None:
            cfg = with_overrides(cfg, far_scan=scan)
        stages = origin.get("earlier_stages", [])
    if origin:
        cfg = with_settings_kept_from(cfg, origin.get("config", {}), given)
    env = LLCEnv(cfg.env)
    runner = OnPolicyRunner(env, teacher_runner_cfg(cfg), log_dir=str(run_dir))
    log_mirror_error_cheaply(runner.alg.symmetry)
    # loading a state copies into the parameter and keeps it held
    runner.alg.get_policy().distribution.std_param.requires_grad_(not cfg.hold_std)
    if seed is None and (not resume or (not own and not training_state_path(out).is_file())):
        start_at_prior(runner.alg.get_policy())
    arch = teacher_architecture(cfg)

    def rescale(r):
        scale_action_std(r.alg.get_policy(), cfg.stage_std_scale)

    def export(r, progress):
        weights = told_actor_weights(r.alg.get_policy().state_dict(),
                                     cfg.env.actor_told_friction, cfg.env.far_scan)
        save_checkpoint(out, weights, arch,
                        layout.layout_signature(cfg.env.gait_lateral_lift, cfg.env.far_scan),
                        {"kind": "llc_teacher", "command": command_line(),
                         "config": asdict(cfg), "curriculum": env.curriculum_state(),
                         **progress, **({"earlier_stages": stages} if stages else {})})

    # only on loading the new stage's seed: a later resume of its run keeps the scaled std
    return train_in_chunks(runner, cfg, run_dir, out, export, resume, seed,
                           after_resume=rescale if seed is not None and new_stage_from
                           else None, seed_starts_a_stage=new_stage_from is not None)


def train_student(cfg: StudentTrainConfig, run_dir: Path, out: Path | None = None,
                  resume: bool = True, new_stage_from: Path | None = None,
                  given: frozenset[str] | None = None) -> dict:
    """DAgger on the student from cfg's teacher. `new_stage_from` (a student checkpoint)
    starts a new stage from it, with its own wall-clock budget, for a run that has nothing
    of its own to resume from: from its training state where one is beside it, else from
    its weights alone, with a fresh optimizer. A run that goes on from a checkpoint keeps
    its sideways share unless `given` names it, as in train_teacher."""
    torch.set_num_threads(1)
    teacher_path = Path(cfg.teacher_checkpoint)
    teacher = load_checkpoint(teacher_path, layout.expected_signature)
    second_teachers = _load_second_teachers(cfg, teacher)  # before the run folder is touched
    # the student acts through its teacher's gait prior and sees its height scan
    cfg = with_policy_layout_of(cfg, teacher["layout"])
    if not resume:
        set_aside_earlier_run(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    out = out or CHECKPOINT_DIR / "llc_student.pt"
    own = latest_run_checkpoint(run_dir) is not None and resume
    seed, stages, weights = None, [], None
    goes_on = resume and (own or training_state_path(out).is_file())
    if new_stage_from is not None and goes_on:
        log.info("the run has a training state of its own: resuming it, not %s",
                 new_stage_from)
    elif new_stage_from is not None:
        source = Path(new_stage_from)
        stages = earlier_stages(source)
        if training_state_path(source).is_file():
            seed = (widened_student_seed(source, run_dir, cfg.env.far_scan), source)
        else:
            weights = student_weights(source, cfg.env.far_scan)
    # the metadata of the checkpoint it goes on from
    origin = (checkpoint_metadata(Path(new_stage_from)) if seed or weights else
              resumed_metadata(run_dir, out) if goes_on else {})
    if seed is None and weights is None:
        stages = origin.get("earlier_stages", [])
    if origin:
        cfg = with_settings_kept_from(cfg, origin.get("config", {}), given)
    env = LLCEnv(cfg.env)
    runner = DistillationRunner(env, student_runner_cfg(cfg, teacher["architecture"]),
                                log_dir=str(run_dir))
    fresh = not own and not training_state_path(out).is_file()
    if seed is None and (fresh or not resume):
        runner.alg.load({"actor_state_dict": teacher["state_dict"]}, None, strict=True)
        # distil on what the teacher was trained on at the end: its open terrain levels and
        # command ranges, not flat ground and half-range commands
        curriculum = _teacher_curriculum(Path(cfg.teacher_checkpoint))
        if curriculum is not None:
            env.load_curriculum_state(curriculum)
    if weights is not None:
        start_from_student_weights(runner, Path(new_stage_from), *weights)
        set_rollout_std(runner.alg.get_policy(), cfg.rollout_std)
    arch = student_architecture(cfg)
    teacher_iterations = checkpoint_metadata(teacher_path).get("iterations")
    labels = _install_second_teachers(runner, env, cfg, second_teachers)

    def distil_from_the_configured_teacher(r):
        # a training state holds the teacher it was distilled from; a resumed student learns
        # from the configured one instead (e.g. a teacher that has trained on since)
        r.alg.load({"actor_state_dict": teacher["state_dict"]}, None, strict=True)
        log.info("distilling from %s (%s iterations)", teacher_path, teacher_iterations)
        # and at the configured learning rate, not the one saved with the optimizer's state
        for group in r.alg.optimizer.param_groups:
            group["lr"] = cfg.learning_rate
        r.alg.learning_rate = cfg.learning_rate
        set_rollout_std(r.alg.get_policy(), cfg.rollout_std)

    def export(r, progress):
        for role, split in labels.items():
            log.info("labels from the %s teacher since the last export: %.1f %%", role,
                     100 * split.take_other_share())
        save_checkpoint(out, r.alg.get_policy().state_dict(), arch,
                        layout.layout_signature(cfg.env.gait_lateral_lift, cfg.env.far_scan),
                        {"kind": "llc_student", "command": command_line(),
                         "config": asdict(cfg), "teacher": cfg.teacher_checkpoint,
                         "teacher_iterations": teacher_iterations, **progress,
                         **{f"{role}_teacher": path for role, path in
                            _second_teacher_paths(cfg).items()},
                         **({"earlier_stages": stages} if stages else {})})

    return train_in_chunks(runner, cfg, run_dir, out, export, resume, seed,
                           after_resume=distil_from_the_configured_teacher,
                           sitting={"teacher_iterations": teacher_iterations},
                           seed_starts_a_stage=seed is not None)


def _second_teacher_paths(cfg: StudentTrainConfig) -> dict[str, str]:
    """The teachers besides --teacher that cfg names, by role ("flat", "stairs", "steps")."""
    return {role: path for role, path in (("flat", cfg.flat_teacher_checkpoint),
                                          ("stairs", cfg.stairs_teacher_checkpoint),
                                          ("steps", cfg.steps_teacher_checkpoint))
            if path is not None}


def _load_second_teachers(cfg: StudentTrainConfig, teacher: dict) -> dict[str, tuple]:
    """{role: (path, loaded checkpoint)} of the teachers cfg names besides --teacher, each
    checked to act through the teacher's network and layout."""
    from policies.llc.two_teachers import check_fits_teacher

    loaded = {}
    for role, path in _second_teacher_paths(cfg).items():
        loaded[role] = (path, load_checkpoint(Path(path), layout.expected_signature))
        check_fits_teacher(loaded[role][1], teacher, path)
    return loaded


def _install_second_teachers(runner, env: LLCEnv, cfg: StudentTrainConfig,
                             loaded: dict[str, tuple]) -> dict:
    """The SplitTeachers put into the runner for the loaded second teachers, by role; the
    stairs one after the flat one, so it labels the stairs tiles' flat treads too."""
    from policies.llc import two_teachers

    picks = {"flat": two_teachers.on_flat_ground(cfg.env.far_scan),
             "stairs": two_teachers.over_tiles(env, STAIRS_COLUMNS),
             "steps": two_teachers.over_edges_of_tiles(env, STEP_COLUMNS, cfg.env.far_scan)}
    splits = {}
    for role, (path, checkpoint) in loaded.items():
        log.info("%s labels from %s (%s iterations)", role, path,
                 checkpoint_metadata(Path(path)).get("iterations"))
        splits[role] = two_teachers.install_second_teacher(runner.alg, checkpoint, path,
                                                           picks[role])
    return splits


def _student_scan_widening(source: Path, far_scan: bool) -> tuple | None:
    """The (old, new) student and teacher terms that a stage with `far_scan` from the student
    checkpoint `source` widens, or None where the layouts agree."""
    old = checkpoint_metadata(source).get("layout", {})
    if layout.far_scan_of(old) == far_scan:
        return None
    if not far_scan:
        raise CheckpointError(f"{source} observes the far scan and its teacher does not: a "
                              f"student stage learns from a teacher that sees what it sees")
    return (old["student_terms"], layout.group_terms("student", True),
            old["teacher_terms"], layout.group_terms("teacher", True))


def widened_student_seed(source: Path, run_dir: Path, far_scan: bool) -> Path:
    """The training state beside the student checkpoint `source`, widened to the far scan
    where its teacher has it and `source` not (policies/llc/widen.py), in the run folder."""
    from policies.llc.widen import widen_student_training_state

    state_path = training_state_path(source)
    terms = _student_scan_widening(source, far_scan)
    if terms is None:
        return state_path
    state = widen_student_training_state(
        torch.load(state_path, map_location="cpu", weights_only=True), *terms)
    seed = run_dir / f"widened_{source.stem}.pt"
    torch.save(state, seed)
    return seed


def student_weights(source: Path, far_scan: bool = False) -> tuple[dict, int]:
    """The weights and iteration count of a student checkpoint whose training state was not
    kept (a run folder off the repository, on another machine), widened to the far scan
    where its teacher has it and `source` not."""
    from policies.llc.widen import old_columns, widen_model

    checkpoint = load_checkpoint(source, layout.expected_signature)
    kind = checkpoint_metadata(source).get("kind")
    if kind != "llc_student":
        raise CheckpointError(f"{source}: a new student stage starts from a student checkpoint"
                              f" (this one is {kind!r}) or from its "
                              f"{training_state_path(source).name}")
    weights, terms = checkpoint["state_dict"], _student_scan_widening(source, far_scan)
    if terms is not None:
        columns, width = old_columns(terms[0], terms[1])
        weights = widen_model(weights, columns, width, terms[0], terms[1])
    return weights, int(checkpoint_metadata(source).get("iterations", 0))


def start_from_student_weights(runner, source: Path, state_dict: dict, iterations: int) -> None:
    """Put a student checkpoint's weights into a fresh distillation run, which counts on from
    its iterations; Adam starts anew at the configured rate."""
    try:
        runner.alg.get_policy().load_state_dict(state_dict, strict=True)
    except RuntimeError as err:
        raise CheckpointError(f"{source}: its weights do not fit this student's architecture:"
                              f" {err}") from err
    runner.current_learning_iteration = iterations
    log.info("a new stage from the weights of %s (iteration %d), with a fresh optimizer",
             source, iterations)


def _teacher_curriculum(teacher_checkpoint: Path) -> dict | None:
    meta = teacher_checkpoint.with_suffix(".json")
    return json.loads(meta.read_text()).get("curriculum") if meta.is_file() else None


def with_overrides(cfg, **env_overrides):
    """A copy of a train config with some environment fields changed."""
    return replace(cfg, env=replace(cfg.env, **env_overrides))


def with_policy_layout_of(cfg, checkpoint_layout: dict):
    """A copy of a train config whose environment acts through the gait prior of a checkpoint
    and observes its height scan (its layout record): a run that goes on, or a student, keeps
    the prior and the scan it learned on."""
    return with_overrides(cfg, gait_lateral_lift=layout.policy_lateral_lift(checkpoint_layout),
                          far_scan=layout.far_scan_of(checkpoint_layout))


def with_settings_kept_from(cfg, checkpoint_config: dict, given: frozenset[str] | None):
    """A copy of a train config that keeps the reward scales, the sideways-command share
    and the actor's told joint friction of a checkpoint's config (its metadata's `config`),
    except those named in `given` (reward term names, "lateral_probability",
    "actor_told_friction"): the settings this sitting's caller chose. `given=None` means the
    caller chose them all. Until the nineteenth sitting a sitting that did not repeat
    `--reward` and `--lateral-share` trained on the defaults; a told actor shown each
    robot's own friction would meet inputs it never learned from."""
    if given is None:
        return cfg
    env = checkpoint_config.get("env", {})
    rewards = {k: v for k, v in known_reward_scales(env.get("rewards", {})).items()
               if k not in given}
    share = ({"lateral_probability": env["lateral_probability"]}
             if "lateral_probability" in env and "lateral_probability" not in given else {})
    if env.get("actor_told_friction") is not None and "actor_told_friction" not in given:
        share["actor_told_friction"] = tuple(env["actor_told_friction"])
    kept = with_overrides(cfg, rewards=replace(cfg.env.rewards, **rewards), **share)
    differ = [f"{k}={v}" for k, v in {**rewards, **share}.items()
              if v != getattr(cfg.env.rewards if k in rewards else cfg.env, k)]
    if differ:
        log.info("kept from the checkpoint (not given on this command line): %s",
                 ", ".join(differ))
    return kept


def with_reward_scales(cfg, scales: dict[str, float]):
    """A copy of a train config with some reward scales changed (names of `RewardScales`)."""
    known = reward_term_names()
    unknown = sorted(set(scales) - known)
    if unknown:
        raise ValueError(f"unknown reward term(s) {', '.join(unknown)}; the terms are "
                         f"{', '.join(sorted(known))}")
    return with_overrides(cfg, rewards=replace(cfg.env.rewards, **scales))


