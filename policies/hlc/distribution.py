"""The HLC's bounded action distribution: a Beta per axis, parameterised by its mean and
concentration, both through a sigmoid (paper, "Bounded Action Space" and "Network
Architecture"; Chou et al. 2017), mapped linearly onto ACTION_BOUNDS.

With mean m in (0, 1) and concentration k: alpha = m k, beta = (1 - m) k, so the policy moves
its mean and its certainty separately; k >= CONCENTRATION_MIN keeps alpha + beta >= 2, which
at m = 0.5 is the uniform distribution, the widest it can be.
"""

import torch
from rsl_rl.modules.distribution import Distribution
from torch import nn
from torch.distributions import Beta

from policies.hlc.layout import ACTION_BOUNDS

CONCENTRATION_MIN = 2.0
CONCENTRATION_MAX = 60.0
MEAN_EPS = 1e-3  # keeps alpha and beta off zero


def mean_concentration(raw: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(..., 2, d) network output -> mean in (0, 1) and concentration, each (..., d)."""
    raw_mean, raw_concentration = torch.unbind(raw, dim=-2)
    mean = MEAN_EPS + (1 - 2 * MEAN_EPS) * torch.sigmoid(raw_mean)
    k = CONCENTRATION_MIN + (CONCENTRATION_MAX - CONCENTRATION_MIN) * torch.sigmoid(
        raw_concentration)
    return mean, k


class BoundedBeta(Distribution):
    """rsl-rl distribution module (its `Distribution` contract) over ACTION_BOUNDS."""

    def __init__(self, output_dim: int, bounds=ACTION_BOUNDS) -> None:
        super().__init__(output_dim)
        low = torch.tensor([b[0] for b in bounds], dtype=torch.float32)
        high = torch.tensor([b[1] for b in bounds], dtype=torch.float32)
        self.register_buffer("low", low)
        self.register_buffer("scale", high - low)
        self._alpha = self._beta = None
        self._distribution = None
        Beta.set_default_validate_args(False)

    def update(self, mlp_output: torch.Tensor) -> None:
        mean, k = mean_concentration(mlp_output)
        self._alpha, self._beta = mean * k, (1 - mean) * k
        self._distribution = Beta(self._alpha, self._beta)

    def sample(self) -> torch.Tensor:
        return self._distribution.sample() * self.scale + self.low

    def deterministic_output(self, mlp_output: torch.Tensor) -> torch.Tensor:
        mean, _ = mean_concentration(mlp_output)
        return mean * self.scale + self.low

    def as_deterministic_output_module(self) -> nn.Module:
        return _MeanOutput(self.low, self.scale)

    @property
    def input_dim(self) -> list[int]:
        return [2, self.output_dim]

    @property
    def mean(self) -> torch.Tensor:
        return self._alpha / (self._alpha + self._beta) * self.scale + self.low

    @property
    def std(self) -> torch.Tensor:
        return self._distribution.stddev * self.scale

    @property
    def entropy(self) -> torch.Tensor:
        return (self._distribution.entropy() + torch.log(self.scale)).sum(dim=-1)

    @property
    def params(self) -> tuple[torch.Tensor, ...]:
        return self._alpha, self._beta

    def log_prob(self, outputs: torch.Tensor) -> torch.Tensor:
        unit = ((outputs - self.low) / self.scale).clamp(1e-6, 1 - 1e-6)
        return (self._distribution.log_prob(unit) - torch.log(self.scale)).sum(dim=-1)

    def kl_divergence(self, old_params, new_params) -> torch.Tensor:
        return torch.distributions.kl_divergence(Beta(*old_params), Beta(*new_params)).sum(-1)

    def init_mlp_weights(self, mlp: nn.Module) -> None:
        """Zero output layer: every robot starts at the middle of the bounds (v_x 0.5 m/s)
        with the middle concentration (a std of ~0.26 m/s in v_x)."""
        nn.init.zeros_(mlp[-2].weight)
        nn.init.zeros_(mlp[-2].bias)


class _MeanOutput(nn.Module):
    def __init__(self, low: torch.Tensor, scale: torch.Tensor):
        super().__init__()
        self.register_buffer("low", low.clone())
        self.register_buffer("scale", scale.clone())

    def forward(self, mlp_output: torch.Tensor) -> torch.Tensor:
        mean, _ = mean_concentration(mlp_output)
        return mean * self.scale + self.low
