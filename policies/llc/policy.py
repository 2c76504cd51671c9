"""The trained LLC for inference: load a committed checkpoint, act on observation vectors."""

from pathlib import Path

import numpy as np
import torch
from rsl_rl.models import MLPModel, RNNModel
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout
from policies.llc.train import model_kwargs

CONTROLLERS = {"llc": "llc_student.pt", "llc-student": "llc_student.pt",
               "llc-teacher": "llc_teacher.pt"}


class LLCPolicy:
    """A teacher (MLP) or student (GRU) policy over `num_robots` robots, on the CPU."""

    def __init__(self, path: Path, num_robots: int = 1):
        payload = load_checkpoint(path, layout.expected_signature)
        self.lateral_lift = layout.policy_lateral_lift(payload["layout"])
        self.far_scan = layout.far_scan_of(payload["layout"])
        arch = payload["architecture"]
        self.group = arch["obs_group"]
        self.obs_dim = arch["obs_dim"]
        if self.group not in ("teacher", "student") or \
                self.obs_dim != layout.obs_dim(self.group, self.far_scan):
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

    @torch.inference_mode()
    def act(self, obs: np.ndarray) -> np.ndarray:
        """(n, obs_dim) observations -> (n, 16) actions."""
        x = torch.as_tensor(np.asarray(obs, dtype=np.float32)).reshape(-1, self.obs_dim)
        td = TensorDict({self.group: x}, batch_size=[len(x)])
        return self.model(td).numpy().astype(float)
