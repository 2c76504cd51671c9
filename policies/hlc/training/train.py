"""`citynav train hlc [--stage surrogate|full]`: PPO (rsl-rl-lib) on the HLC, stage by stage.

Each stage trains in its own run folder (`runs/hlc/<stage>/`, rsl-rl's model_N.pt) and exports
`policies/checkpoints/hlc.pt` (+ .json) and the full training state beside it after every
chunk of `save_interval` iterations; running a stage again resumes its folder. The full stage
starts from the training state that the surrogate stage exported.
"""

import logging
from dataclasses import asdict
from pathlib import Path

import torch
from rsl_rl.runners import OnPolicyRunner

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, file_sha256, save_checkpoint
from policies.hlc import layout as L
from policies.hlc.model import architecture
from policies.hlc.policy import LLC_CHECKPOINT
from policies.hlc.training.recipe import STAGES, StageConfig
from policies.hlc.training.response import RESPONSE_PATH
from policies.llc.training.runs import (
    REPO,
    checkpoint_metadata,
    command_line,
    latest_run_checkpoint,
    set_aside_earlier_run,
    train_in_chunks,
    training_state_path,
)

log = logging.getLogger(__name__)
RUNS = REPO / "runs" / "hlc"
OUT = CHECKPOINT_DIR / "hlc.pt"
RECIPE = "policies/hlc/training/recipe.py"


def runner_cfg(cfg: StageConfig) -> dict:
    arch = architecture(cfg.hidden_dims)
    model = {"class_name": "policies.hlc.model:HLCModel", "hidden_dims": list(cfg.hidden_dims),
             "activation": "elu", "obs_normalization": True}
    return {"num_steps_per_env": cfg.num_steps_per_env, "save_interval": cfg.save_interval,
            "obs_groups": {"actor": arch["actor_groups"], "critic": arch["critic_groups"]},
            "actor": {**model, "distribution_cfg": arch["distribution"]},
            "critic": {**model, "coarse_scan": arch["critic_coarse_scan"]},
            "algorithm": {"class_name": "PPO", "schedule": "adaptive", **asdict(cfg.ppo)},
            "logger": "tensorboard", "check_for_nan": True}


def make_env(cfg: StageConfig):
    if cfg.name == "surrogate":
        from policies.hlc.training.surrogate_env import surrogate_env

        return surrogate_env(cfg.task)
    from policies.hlc.training.full_motion import full_sim_env

    return full_sim_env(cfg.task, cfg.physics_dt)


def train_hlc(stage: str, runs: Path = RUNS, out: Path = OUT, iterations: int | None = None,
              num_envs: int | None = None, max_wall_s: float | None = None,
              fresh: bool = False) -> dict:
    """One stage of the recipe; `iterations` and `num_envs` override it (smoke runs)."""
    torch.set_num_threads(1)
    cfg = STAGES[stage]()
    if iterations is not None:
        cfg.iterations, cfg.save_interval = iterations, min(cfg.save_interval, iterations)
    if num_envs is not None:
        cfg.task.num_envs = num_envs
    run_dir = Path(runs) / stage
    if fresh:
        set_aside_earlier_run(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    own = latest_run_checkpoint(run_dir) is not None
    seed, earlier = None, []
    if stage == "full":
        meta = checkpoint_metadata(out)
        earlier = [r for r in meta.get("stages", []) if r.get("stage") == "surrogate"]
        seed = None if own else training_state_path(out)
        if not earlier or (seed is not None and not seed.is_file()):
            raise CheckpointError(f"{out}: the full stage starts from the surrogate stage's "
                                  f"export and its training state; run "
                                  "`citynav train hlc --stage surrogate` first")
        # rsl-rl counts iterations on from the state it loads: the stage's own come after
        cfg.iterations += earlier[0]["iterations"]
    env = make_env(cfg)
    runner = OnPolicyRunner(env, runner_cfg(cfg), log_dir=str(run_dir))
    arch = {**architecture(cfg.hidden_dims), "llc_sha256": file_sha256(LLC_CHECKPOINT)}

    def export(r, progress: dict) -> None:
        record = {"stage": stage, "recipe": RECIPE, "config": asdict(cfg), **progress}
        save_checkpoint(out, r.alg.get_policy().state_dict(), arch, L.layout_signature(),
                        {"kind": "hlc", "stage": stage, "command": command_line(),
                         "llc_checkpoint": LLC_CHECKPOINT.name, "llc_sha256": arch[
                             "llc_sha256"], "recipe": RECIPE,
                         "llc_response_sha256": file_sha256(RESPONSE_PATH),
                         "env_steps": sum(s["env_steps"] for s in earlier)
                         + progress["env_steps"],
                         "wall_clock_s": sum(s["wall_clock_s"] for s in earlier)
                         + progress["wall_clock_s"],
                         "stages": [*earlier, record],
                         # where a resumed run of this stage goes on from (runs.py)
                         "runs": progress["runs"], "started_at": progress["started_at"]})

    return train_in_chunks(runner, cfg, run_dir, out, export, stage, seed, None, 0,
                           max_wall_s)
