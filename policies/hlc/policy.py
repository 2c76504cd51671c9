"""The trained HLC for inference: load the committed checkpoint, act on observations.

The HLC was trained on one particular LLC (its commands mean what that LLC does with them, and
its input includes that LLC's hidden state), so loading refuses a checkpoint whose recorded
LLC hash is not the committed LLC's. Like policies/llc/policy.py it imports no training code.
"""

from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, file_sha256, load_checkpoint
from policies.hlc import layout as L
from policies.hlc.model import HLCModel

HLC_CHECKPOINT = CHECKPOINT_DIR / "hlc.pt"
LLC_CHECKPOINT = CHECKPOINT_DIR / "llc_student.pt"


def dummy_observation(groups: list[str], n: int = 1) -> TensorDict:
    sizes = {**L.GROUP_SIZES, "privileged": L.PRIVILEGED_SIZE}
    return TensorDict({g: torch.zeros(n, sizes[g]) for g in groups}, batch_size=[n])


def build_actor(arch: dict) -> HLCModel:
    groups = arch["actor_groups"]
    return HLCModel(dummy_observation(groups), {"actor": groups}, "actor", arch["output_dim"],
                    hidden_dims=tuple(arch["hidden_dims"]), activation=arch["activation"],
                    obs_normalization=arch["obs_normalization"],
                    distribution_cfg=dict(arch["distribution"]))


class HLCPolicy:
    """The HLC's actor on the CPU; `act` gives the Beta means (inside ACTION_BOUNDS)."""

    def __init__(self, path: Path = HLC_CHECKPOINT, llc_checkpoint: Path = LLC_CHECKPOINT):
        payload = load_checkpoint(path, L.layout_signature())
        arch = payload["architecture"]
        trained_with = arch.get("llc_sha256")
        committed = file_sha256(llc_checkpoint)
        if trained_with != committed:
            raise CheckpointError(
                f"{path}: trained with the LLC whose sha256 is {trained_with}, but "
                f"{llc_checkpoint} has {committed}; train the HLC again on this LLC "
                "(`citynav train hlc`)")
        self.model = build_actor(arch)
        try:
            self.model.load_state_dict(payload["state_dict"])
        except RuntimeError as err:
            raise CheckpointError(f"{path}: weights do not fit the architecture: {err}") from err
        self.model.eval()
        self.architecture = arch

    @classmethod
    def load(cls, path: Path | None = None, num_robots: int = 1) -> "HLCPolicy":
        """The committed HLC (or `path`); one policy acts for any number of robots."""
        return cls(Path(path) if path else HLC_CHECKPOINT)

    @torch.inference_mode()
    def act(self, obs: TensorDict) -> np.ndarray:
        """Observations of n robots (observation.HLCObserver) -> (n, 3) commands."""
        return self.model(obs).numpy().astype(float)
