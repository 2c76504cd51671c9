"""Committed policy checkpoints: small weight files with a metadata file beside them.

`<name>.pt` holds only tensors and plain data (loadable with `torch.load(weights_only=True)`):
the model's state dict, its architecture and the observation/action layout it was trained with.
`<name>.json` repeats the metadata for people and tools (layout, action scaling, command
ranges, training command and config, env-steps, wall-clock, code version).
Loading refuses a checkpoint whose layout differs from the code's, naming the difference.
"""

import json
import subprocess
from collections.abc import Callable
from pathlib import Path

import torch

CHECKPOINT_DIR = Path(__file__).resolve().parent / "checkpoints"


class CheckpointError(RuntimeError):
    """A checkpoint that is missing, unreadable or does not match the code."""


def code_version() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, cwd=CHECKPOINT_DIR, timeout=5).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def save_checkpoint(path: Path, state_dict: dict, architecture: dict, layout: dict,
                    metadata: dict) -> None:
    """Write `<path>` (weights) and `<path>.json` (metadata), each atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {"state_dict": {k: v.detach().cpu().clone() for k, v in state_dict.items()},
               "architecture": architecture, "layout": layout}
    tmp = path.with_suffix(".pt.tmp")
    torch.save(payload, tmp)
    tmp.replace(path)
    meta = {"architecture": architecture, "layout": layout, "code_version": code_version(),
            **metadata}
    meta_path = path.with_suffix(".json")
    tmp_meta = meta_path.with_suffix(".json.tmp")
    tmp_meta.write_text(json.dumps(meta, indent=1, default=str) + "\n")
    tmp_meta.replace(meta_path)


def load_checkpoint(path: Path, expected_layout: dict | Callable[[dict], dict]) -> dict:
    """The checkpoint's payload, after checking that its layout is the code's.
    `expected_layout` may be a function of the file's layout, for the parts of a layout that
    are a policy's own (the LLC's gait prior)."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found (train it with `citynav train`)")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:
        raise CheckpointError(f"{path}: not a readable checkpoint: {err}") from err
    if not isinstance(payload, dict) or not {"state_dict", "layout", "architecture"} <= set(
            payload):
        raise CheckpointError(f"{path}: not a citynav checkpoint (no state_dict/layout)")
    if callable(expected_layout):
        expected_layout = expected_layout(payload["layout"])
    diff = _differences(payload["layout"], expected_layout)
    if diff:
        raise CheckpointError(f"{path}: trained with another observation/action layout: "
                              + "; ".join(diff[:5]))
    return payload


def _differences(found, expected, prefix: str = "") -> list[str]:
    if isinstance(found, dict) and isinstance(expected, dict):
        out = []
        for key in sorted(set(found) | set(expected)):
            if key not in found or key not in expected:
                out.append(f"{prefix}{key} only in the {'code' if key in expected else 'file'}")
            else:
                out += _differences(found[key], expected[key], f"{prefix}{key}.")
        return out
    if isinstance(found, list | tuple) and isinstance(expected, list | tuple):
        if len(found) == len(expected):
            return [d for i, (f, e) in enumerate(zip(found, expected, strict=True))
                    for d in _differences(f, e, f"{prefix}{i}.")]
    elif found == expected or (isinstance(found, float | int) and isinstance(expected, float | int)
                               and abs(found - expected) < 1e-9):
        return []
    if found == expected:
        return []
    return [f"{prefix.rstrip('.')}: file has {found!r}, code has {expected!r}"]


def file_sha256(path: Path) -> str:
    """The sha256 of a checkpoint file: how one policy names the policy it was trained with."""
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()
