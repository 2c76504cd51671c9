"""`citynav train llc-pick RUN_DIR --iteration N --like CKPT --out OUT`: one of a training
run's saved checkpoints (rsl-rl's `model_N.pt`) exported as a policy checkpoint.

A run exports its last policy only (its --out), but a stage's best policy need not be its
last: the saved checkpoints of one stage differ by as much as the stage moves them
(`citynav bench llc-run`, docs/llc.md, twenty-eighth and twenty-ninth sittings). The pick
takes the architecture, layout and metadata of the run's exported checkpoint (`like`) and the
weights of `model_N.pt`, and writes beside it the runner state as the training state, so
that `--new-stage-from OUT` goes on from the picked policy.
"""

import json
from pathlib import Path

import torch

from policies.checkpoints import CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.told import told_actor_weights

# rsl-rl's runner state: the policy's weights under the teacher's or the student's key
POLICY_KEYS = {"teacher": "actor_state_dict", "student": "student_state_dict"}


def runner_state(path: Path) -> dict:
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # as load_checkpoint: torch raises many kinds on a bad file
        raise CheckpointError(f"{path}: not a readable runner state: {err}") from err
    if not isinstance(state, dict):
        raise CheckpointError(f"{path}: not a runner state")
    return state


def policy_weights(path: Path, group: str, state: dict | None = None) -> dict:
    """The policy's state dict from a runner state of a teacher or student run."""
    state = runner_state(path) if state is None else state
    key = POLICY_KEYS[group]
    if key not in state:
        raise CheckpointError(f"{path}: no {key} (not a {group} run, or not a runner state)")
    return state[key]


def pick_checkpoint(run_dir: Path, iteration: int, like: Path, out: Path) -> dict:
    """Write `out` (+ .json, + training state) from `run_dir/model_<iteration>.pt`."""
    from policies.llc.policy import LLCPolicy
    from policies.llc.train import training_state_path

    run_dir, like, out = Path(run_dir), Path(like), Path(out)
    if out.resolve() == like.resolve():
        raise ValueError(f"--out {out}: that is --like; the pick would overwrite the run's "
                         "exported checkpoint")
    source = run_dir / f"model_{iteration}.pt"
    if not source.is_file():
        raise CheckpointError(f"{source}: no such checkpoint in the run")
    payload = load_checkpoint(like, layout.expected_signature)
    state = runner_state(source)
    weights = policy_weights(source, payload["architecture"]["obs_group"], state)
    try:
        LLCPolicy(like).model.load_state_dict(weights)
    except RuntimeError as err:
        raise CheckpointError(f"{source}: weights do not fit {like}: {err}") from err
    meta = json.loads(like.with_suffix(".json").read_text())
    # a told PPO run's actor, folded as its exports are
    exported = told_actor_weights(weights, meta.get("config", {}).get("env", {}).get(
        "actor_told_friction"), layout.far_scan_of(payload["layout"]))
    # rsl-rl names a state after the last iteration it holds, counted from 0
    done = iteration + 1
    steps_per_iteration = meta["env_steps"] / meta["iterations"]
    picked = {"run_checkpoint": str(source), "iteration": iteration, "like": str(like),
              "like_iterations": meta["iterations"],
              "note": "the sittings and wall-clock are those of the whole run up to `like`; "
                      "the training state's curricula are the run's at `like`"}
    meta.update(iterations=done, env_steps=round(done * steps_per_iteration), picked=picked)
    for key in ("architecture", "layout", "code_version"):  # save_checkpoint writes these
        meta.pop(key, None)
    save_checkpoint(out, exported, payload["architecture"], payload["layout"], meta)
    # the runner state, with the run's curricula at `like` as its infos (model_N.pt keeps
    # none), and the record that save_training_state writes beside it
    like_state = training_state_path(like)
    curriculum = meta.get("curriculum")
    if like_state.is_file():
        curriculum = (runner_state(like_state).get("infos") or {}).get("curriculum", curriculum)
    state_path = training_state_path(out)
    torch.save({**state, "infos": {"curriculum": curriculum}}, state_path)
    record_path = like_state.with_suffix(".json")
    record = json.loads(record_path.read_text()) if record_path.is_file() else {
        "kind": "rsl-rl training state", "config": meta.get("config")}
    record.update(policy_checkpoint=out.name, iterations_done=done, picked=picked)
    state_path.with_suffix(".json").write_text(json.dumps(record, indent=1) + "\n")
    return {"out": str(out), "iterations": done, "from": str(source)}
