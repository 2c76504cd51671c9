"""The HLC network (paper, "Network Architecture"): an rsl-rl model whose latent is built from
encoders per input kind, followed by its MLP head and the bounded Beta distribution.

  scan        3 stacked height scans (31 x 21) -> 3-layer 2-D CNN -> MLP layer (128); the
              critic (`coarse_scan`) max-pools them to 8 x 6 cells and uses one linear layer
              instead, which halves the cost of a PPO update on the CPU
  memory      20 visited positions x 4 features -> point-wise 1-D CNN, max pool (PointNet) (32)
  llc_hidden  the LLC's GRU state -> linear layer initialised to zero (64): the surrogate stage
              trains with a zero hidden state, and the full-simulation stage starts from
              exactly the surrogate policy and learns to use it
  state, privileged (critic) -> normalised, into the head as they are
"""

import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict
from torch import nn

from policies.hlc import layout as L
from policies.observations import HLC_SCAN_SHAPE

SCAN_LATENT = 128
MEMORY_LATENT = 32
HIDDEN_LATENT = 64
ENCODED = ("scan", "memory", "llc_hidden")


class ScanEncoder(nn.Module):
    def __init__(self):
        super().__init__()
        self.cnn = nn.Sequential(
            nn.Conv2d(L.SCAN_DEPTH, 8, 3, stride=2, padding=1), nn.ELU(),
            nn.Conv2d(8, 16, 3, stride=2, padding=1), nn.ELU(),
            nn.Conv2d(16, 16, 3, stride=2, padding=1), nn.ELU(), nn.Flatten())
        with torch.no_grad():
            flat = self.cnn(torch.zeros(1, L.SCAN_DEPTH, *HLC_SCAN_SHAPE)).shape[1]
        self.mlp = nn.Sequential(nn.Linear(flat, SCAN_LATENT), nn.ELU())

    def forward(self, scan: torch.Tensor) -> torch.Tensor:
        return self.mlp(self.cnn(scan.reshape(-1, L.SCAN_DEPTH, *HLC_SCAN_SHAPE)))


class CoarseScanEncoder(nn.Module):
    """The critic's view of the scans: the highest and lowest point of each 4 x 4 cell."""

    def __init__(self):
        super().__init__()
        self.pool = nn.MaxPool2d(4, ceil_mode=True)
        cells = L.SCAN_DEPTH * 2 * -(-HLC_SCAN_SHAPE[0] // 4) * -(-HLC_SCAN_SHAPE[1] // 4)
        self.mlp = nn.Sequential(nn.Linear(cells, SCAN_LATENT), nn.ELU())

    def forward(self, scan: torch.Tensor) -> torch.Tensor:
        x = scan.reshape(-1, L.SCAN_DEPTH, *HLC_SCAN_SHAPE)
        return self.mlp(torch.cat([self.pool(x), -self.pool(-x)], dim=1).flatten(1))


class MemoryEncoder(nn.Module):
    def __init__(self):
        super().__init__()
        self.points = nn.Sequential(nn.Conv1d(L.MEMORY_FEATURES, 16, 1), nn.ELU(),
                                    nn.Conv1d(16, MEMORY_LATENT, 1), nn.ELU())

    def forward(self, memory: torch.Tensor) -> torch.Tensor:
        x = memory.reshape(-1, L.MEMORY_SIZE, L.MEMORY_FEATURES).transpose(1, 2)
        return self.points(x).amax(dim=2)


class HLCModel(MLPModel):
    """Actor or critic; the groups it reads are its `obs_groups[obs_set]`."""

    def __init__(self, obs: TensorDict, obs_groups: dict, obs_set: str, output_dim: int,
                 hidden_dims=(256, 128), activation: str = "elu", obs_normalization: bool = True,
                 distribution_cfg: dict | None = None, coarse_scan: bool = False):
        super().__init__(obs, obs_groups, obs_set, output_dim, hidden_dims, activation,
                         obs_normalization, distribution_cfg)
        self.scan_encoder = CoarseScanEncoder() if coarse_scan else ScanEncoder()
        self.memory_encoder = MemoryEncoder()
        self.hidden_encoder = nn.Linear(L.LLC_HIDDEN, HIDDEN_LATENT)
        nn.init.zeros_(self.hidden_encoder.weight)
        nn.init.zeros_(self.hidden_encoder.bias)

    def _get_obs_dim(self, obs: TensorDict, obs_groups: dict, obs_set: str):
        plain = [g for g in obs_groups[obs_set] if g not in ENCODED]
        return plain, sum(obs[g].shape[-1] for g in plain)

    def _get_latent_dim(self) -> int:
        return self.obs_dim + SCAN_LATENT + MEMORY_LATENT + HIDDEN_LATENT

    def get_latent(self, obs: TensorDict, masks=None, hidden_state=None) -> torch.Tensor:
        plain = super().get_latent(obs)
        return torch.cat([plain, self.scan_encoder(obs["scan"]),
                          self.memory_encoder(obs["memory"]),
                          self.hidden_encoder(obs["llc_hidden"])], dim=-1)


def architecture(hidden_dims=(256, 128)) -> dict:
    """The record stored with a checkpoint, from which `policy.py` rebuilds the actor."""
    return {"class": "HLCModel", "actor_groups": ["scan", "memory", "state", "llc_hidden"],
            "critic_groups": ["scan", "memory", "state", "llc_hidden", "privileged"],
            "hidden_dims": list(hidden_dims), "activation": "elu", "obs_normalization": True,
            "critic_coarse_scan": True,
            "distribution": {"class_name": "policies.hlc.distribution:BoundedBeta"},
            "output_dim": L.NUM_ACTIONS}
