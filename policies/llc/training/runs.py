"""Training runs of a stage: its run folder, chunks of iterations, exports and metadata.

A stage trains in its own run folder (rsl-rl's `model_N.pt`, `curriculum.json`, and
`export.json`, the record of its last export) and exports its policy (`out`, with a `.json`
beside it) after every chunk of `save_interval` iterations, together with the full training
state (`<out stem>_training_state.pt`: policy, critic or teacher, optimizer, curricula) that
a later stage starts from. Running a stage whose folder has checkpoints resumes it.
"""

import glob
import json
import logging
import os
import re
import shlex
import sys
import time
from dataclasses import asdict
from pathlib import Path

import torch

log = logging.getLogger(__name__)

REPO = Path(__file__).resolve().parents[3]
RECIPE = "policies/llc/training/recipe.py"


def repo_path(path: Path | str) -> str:
    """A path as the metadata names it: relative to the repository where it lies inside."""
    path = Path(path).resolve()
    try:
        return str(path.relative_to(REPO))
    except ValueError:
        return str(path)


def command_line() -> str:
    return " ".join(shlex.quote(a) for a in [Path(sys.argv[0]).name, *sys.argv[1:]])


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


def checkpoint_metadata(checkpoint: Path) -> dict:
    meta = Path(checkpoint).with_suffix(".json")
    return json.loads(meta.read_text()) if meta.is_file() else {}


def run_record_path(run_dir: Path) -> Path:
    return run_dir / "export.json"


def run_record(run_dir: Path) -> dict:
    """The metadata of the run folder's last export ({} for a folder without one)."""
    path = run_record_path(run_dir)
    return json.loads(path.read_text()) if path.is_file() else {}


def training_state_path(out: Path) -> Path:
    """Where the full training state is kept beside a checkpoint."""
    return out.with_name(out.stem + "_training_state.pt")


def curriculum_path(run_dir: Path) -> Path:
    return run_dir / "curriculum.json"


def save_training_state(runner, out: Path, cfg, stage: str) -> None:
    """The full runner state (rsl-rl format, with the env's curricula as its infos) and a
    metadata file saying what it is."""
    path = training_state_path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    runner.save(str(path), infos={"curriculum": runner.env.curriculum_state()})
    path.with_suffix(".json").write_text(json.dumps({
        "kind": "rsl-rl training state", "policy_checkpoint": out.name, "stage": stage,
        "iterations_done": runner.current_learning_iteration + 1, "config": asdict(cfg),
        "resume": "a later stage of the recipe whose source is this stage starts from this "
                  "file"}, indent=1, default=str) + "\n")


def stage_record(checkpoint: Path) -> dict:
    """What the lineage of a later stage records of the stage that exported `checkpoint`."""
    meta = checkpoint_metadata(checkpoint)
    return {"stage": meta.get("stage"), "code_version": meta.get("code_version"),
            **{k: meta.get(k) for k in ("iterations", "env_steps", "wall_clock_s")},
            "runs": meta.get("runs", [])}


def lineage(source: Path) -> list[dict]:
    """The stages that trained the checkpoint `source`, its own the last."""
    return [*checkpoint_metadata(source).get("earlier_stages", []), stage_record(source)]


def _on_all_cores(update):
    """Wrap the algorithm's update: MuJoCo is idle then, so torch may use every core; during
    rollouts it stays on one thread (oversubscribing the cores slowed the forward pass 25x)."""

    def wrapped(*args, **kwargs):
        # the cores this process may run on (taskset), not all of the machine's: two torch
        # threads sharing one core spin at every barrier and the update takes 10x longer
        torch.set_num_threads(len(os.sched_getaffinity(0)))
        try:
            return update(*args, **kwargs)
        finally:
            torch.set_num_threads(1)

    return wrapped


def train_in_chunks(runner, cfg, run_dir: Path, out: Path, export, stage: str,
                    seed: Path | None = None, after_load=None, start_env_steps: int = 0,
                    max_wall_s: float | None = None, run_info: dict | None = None) -> dict:
    """Chunks of `save_interval` iterations until `cfg.iterations` or `max_wall_s`, each
    exported by `export(runner, progress)`. The run resumes its folder's latest checkpoint,
    else starts from `seed` (the training state of the stage it goes on from, which
    exported `start_env_steps` env-steps); `after_load(runner, resumed)` runs once a state is
    loaded. `run_info` goes into this run's entry of the metadata."""
    runner.alg.update = _on_all_cores(runner.alg.update)
    own = latest_run_checkpoint(run_dir)
    latest = own or seed
    if latest is not None:
        log.info("%s: resuming from %s", stage, latest)
        infos = runner.load(str(latest)) or {}
        # rsl-rl's own model_N.pt carry no infos: the run folder's curricula are in
        # curriculum.json, written with every export
        curriculum = infos.get("curriculum")
        if curriculum is None and own is not None and curriculum_path(run_dir).is_file():
            curriculum = json.loads(curriculum_path(run_dir).read_text())
        if curriculum is not None:
            runner.env.load_curriculum_state(curriculum)
        runner.current_learning_iteration += 1
        if hasattr(runner.alg, "schedule"):  # PPO: keep the adapted learning rate, which
            # would otherwise restart at the configured one and upset the resumed policy
            runner.alg.learning_rate = runner.alg.optimizer.param_groups[0]["lr"]
        if after_load is not None:
            after_load(runner, own is not None)
    record = run_record(run_dir) if own is not None else {}
    runs = record.get("runs", [])
    started = record.get("started_at", {"iterations": runner.current_learning_iteration,
                                         "env_steps": start_env_steps})
    this_run = {"command": command_line(),
                "start_iteration": runner.current_learning_iteration, **(run_info or {})}
    earlier_s = sum(r.get("wall_clock_s", 0) for r in runs)
    steps_per_iteration = cfg.num_steps_per_env * cfg.env.num_envs
    first = runner.current_learning_iteration
    start = time.time()
    while runner.current_learning_iteration < cfg.iterations:
        chunk = min(cfg.save_interval, cfg.iterations - runner.current_learning_iteration)
        runner.learn(chunk, init_at_random_ep_len=cfg.stagger_episode_starts
                     and runner.current_learning_iteration == first)
        # rsl-rl's convention: the state's iteration is the last one done, and a resumed run
        # starts at the next
        save_training_state(runner, out, cfg, stage)
        runner.current_learning_iteration += 1
        done, elapsed = runner.current_learning_iteration, time.time() - start
        this_run["wall_clock_s"] = round(elapsed)
        export(runner, {"iterations": done,
                        "env_steps": started["env_steps"]
                        + steps_per_iteration * (done - started["iterations"]),
                        "wall_clock_s": round(earlier_s + elapsed), "started_at": started,
                        "runs": [*runs, this_run]})
        curriculum_path(run_dir).write_text(json.dumps(runner.env.curriculum_state()) + "\n")
        # atomically, as the export: a run cut mid-write leaves the record before it
        tmp = run_record_path(run_dir).with_suffix(".json.tmp")
        tmp.write_text(out.with_suffix(".json").read_text())
        tmp.replace(run_record_path(run_dir))
        log.info("%s: iteration %d of %d, %.0f s", stage, done, cfg.iterations, elapsed)
        if max_wall_s is not None and elapsed > max_wall_s:
            log.info("%s: wall-clock limit reached", stage)
            break
    return {"stage": stage, "iterations": runner.current_learning_iteration,
            "complete": runner.current_learning_iteration >= cfg.iterations,
            "run_dir": str(run_dir)}
