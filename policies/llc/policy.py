"""The trained LLC for inference: load a committed checkpoint, act on observation vectors.

This is what a deployed robot (the mission runner, the HLC's training) imports: it loads no
training module (`policies.llc.training`), which a test checks.
"""

import json
from pathlib import Path

import numpy as np
import torch
from rsl_rl.models import MLPModel, RNNModel
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout

CONTROLLERS = {"llc": "llc_student.pt", "llc-student": "llc_student.pt",
               "llc-teacher": "llc_teacher.pt"}
STUDENT_METADATA = "llc_student.json"
CAPABILITY_KEYS = ("max_step_up_m", "max_step_down_m", "max_slope_deg", "max_stair_riser_m")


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


class LLCPolicy:
    """A teacher (MLP) or student (GRU) policy over `num_robots` robots, on the CPU."""

    def __init__(self, path: Path, num_robots: int = 1):
        payload = load_checkpoint(path, layout.expected_signature)
        self.lateral_lift = layout.policy_lateral_lift(payload["layout"])
        arch = payload["architecture"]
        self.group = arch["obs_group"]
        self.obs_dim = arch["obs_dim"]
        if self.group not in ("teacher", "student") or self.obs_dim != layout.obs_dim(self.group):
            raise CheckpointError(f"{path}: observation size {self.obs_dim} for group "
                                  f"{self.group!r} does not match the layout")
        dummy = TensorDict({self.group: torch.zeros(1, self.obs_dim)}, batch_size=[1])
        cls = RNNModel if arch["class"] == "RNNModel" else MLPModel
        self.model = cls(dummy, {"policy": [self.group]}, "policy", arch["output_dim"],
                         **model_kwargs(arch))
        try:
            self.model.load_state_dict(payload["state_dict"])
        except RuntimeError as err:
            raise CheckpointError(f"{path}: weights do not fit the architecture: {err}") from err
        self.model.eval()
        self.is_recurrent = cls is RNNModel
        self.num_robots = num_robots
        self.reset()

    @classmethod
    def load(cls, controller: str = "llc", num_robots: int = 1,
             folder: Path = CHECKPOINT_DIR) -> "LLCPolicy":
        if controller not in CONTROLLERS:
            raise CheckpointError(f"unknown controller {controller!r}; "
                                  f"choose one of {', '.join(CONTROLLERS)}")
        return cls(folder / CONTROLLERS[controller], num_robots)

    def reset(self) -> None:
        """Forget the recurrent state (a new episode)."""
        if self.is_recurrent:
            self.model.reset()

    def hidden_state(self) -> np.ndarray | None:
        """(n, hidden) float32: the student GRU's state after its last step (zeros before
        the first; None for the teacher, which has none); what the HLC observes of the LLC."""
        if not self.is_recurrent:
            return None
        h = self.model.get_hidden_state()
        if h is None:
            return np.zeros((self.num_robots, self.model.rnn.rnn.hidden_size), np.float32)
        return h[-1].numpy().astype(np.float32, copy=True)

    @torch.inference_mode()
    def act(self, obs: np.ndarray) -> np.ndarray:
        """(n, obs_dim) observations -> (n, 16) actions."""
        x = torch.as_tensor(np.asarray(obs, dtype=np.float32)).reshape(-1, self.obs_dim)
        td = TensorDict({self.group: x}, batch_size=[len(x)])
        return self.model(td).numpy().astype(float)


def capabilities(folder: Path = CHECKPOINT_DIR) -> dict:
    """What the shipped student measurably handles, from its metadata (no weights loaded):
    {"max_step_up_m", "max_step_down_m", "max_slope_deg", "max_stair_riser_m", "source"},
    the minimum over the `citynav bench llc` seeds that `source` names."""
    path = Path(folder) / STUDENT_METADATA
    try:
        block = json.loads(path.read_text())["capabilities"]
    except (OSError, json.JSONDecodeError, KeyError, TypeError) as err:
        raise CheckpointError(f"{path}: no readable capabilities block ({err})") from err
    missing = [k for k in CAPABILITY_KEYS if not isinstance(block.get(k), int | float)]
    if missing:
        raise CheckpointError(f"{path}: capabilities lack {', '.join(missing)}")
    return {**{k: float(block[k]) for k in CAPABILITY_KEYS}, "source": str(block.get("source", ""))}
