"""Traversability of the robot-centric elevation map, in the spirit of elevation_mapping's filters.

The 5 cm elevation map is pooled to a coarser planning grid (the highest known height of each
block: conservative), and three filters judge each cell:
- step: the height span of its 3 x 3 neighbourhood above the LLC's step limit;
- slope: the gradient of a plane fitted over ~0.5 m above the LLC's slope limit, where the
  plane fits (a step is the step filter's: a plane over it would read a steep slope);
- roughness: the spread of the neighbourhood about its mean (a soft cost, not a wall).
Cells of the people buffer are untraversable whatever their height. Unknown cells (never seen,
or forgotten) are traversable at a small extra cost: the dome LiDARs cannot see under the robot.
`clearance` is the distance (m) from each cell to the nearest untraversable one.
"""

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from app.autonomy.capabilities import Capabilities


@dataclass(frozen=True)
class TraversabilityConfig:
    pool: int = 2
    """elevation cells per planning cell along each axis (5 cm -> 10 cm)."""
    max_step_m: float = 0.16
    max_slope_deg: float = 25.0
    roughness_m: float = 0.04
    """neighbourhood spread at which the roughness cost is full."""
    curb_m: float = 0.05
    """a height span above this is a curb or step: the follower slows down over it."""

    @classmethod
    def for_llc(cls, caps: Capabilities) -> "TraversabilityConfig":
        """Thresholds a little inside what the LLC measurably handles."""
        return cls(max_step_m=min(caps.max_step_up_m, caps.max_step_down_m) - 0.005,
                   max_slope_deg=caps.max_slope_deg)


@dataclass(frozen=True)
class TraversabilityGrid:
    origin: np.ndarray
    """map-frame (x, y) of the corner of cell (0, 0); axis 0 along x, axis 1 along y."""
    resolution: float
    lethal: np.ndarray
    """(n, n) bool: the robot must not enter."""
    unknown: np.ndarray
    roughness: np.ndarray
    """(n, n) in [0, 1]."""
    curb: np.ndarray
    """(n, n) bool: a step the LLC can take, slowly."""
    clearance: np.ndarray
    """(n, n) m to the nearest lethal cell."""

    def cell_of(self, xy) -> tuple[int, int]:
        ij = np.floor((np.asarray(xy, float) - self.origin) / self.resolution).astype(int)
        n = self.lethal.shape[0]
        return int(np.clip(ij[0], 0, n - 1)), int(np.clip(ij[1], 0, n - 1))

    def center_of(self, ij: np.ndarray) -> np.ndarray:
        return self.origin + (np.asarray(ij, float) + 0.5) * self.resolution

    def contains(self, xy) -> bool:
        ij = np.floor((np.asarray(xy, float) - self.origin) / self.resolution)
        return bool(np.all((ij >= 0) & (ij < self.lethal.shape[0])))


def assess(height: np.ndarray, origin: np.ndarray, resolution: float,
           people: np.ndarray, cfg: TraversabilityConfig) -> TraversabilityGrid:
    """Judge an elevation layer (NaN unknown) with a people mask of the same shape."""
    k = cfg.pool
    n = height.shape[0] // k
    blocks = height[:n * k, :n * k].reshape(n, k, n, k).transpose(0, 2, 1, 3).reshape(n, n, -1)
    known = np.isfinite(blocks).any(axis=2)
    pooled = np.where(known, np.nanmax(np.where(np.isfinite(blocks), blocks, -np.inf), axis=2),
                      np.nan)
    crowd = people[:n * k, :n * k].reshape(n, k, n, k).any(axis=(1, 3))
    res = resolution * k
    # Step: height span of each 3 x 3 neighbourhood of known cells
    high = ndimage.maximum_filter(np.where(known, pooled, -np.inf), size=3, mode="nearest")
    low = ndimage.minimum_filter(np.where(known, pooled, np.inf), size=3, mode="nearest")
    span = np.where(known, high - low, 0.0)
    span[~np.isfinite(span)] = 0.0
    step = span > cfg.max_step_m
    # Slope: a plane fitted over 5 x 5 cells, where it fits (unknown cells take the mean)
    filled = np.where(known, pooled, np.nanmean(pooled) if known.any() else 0.0)
    gradient, residual = plane_fit(filled, res)
    slope = (np.degrees(np.arctan(gradient)) > cfg.max_slope_deg) & (residual < cfg.curb_m / 2)
    slope &= known
    # Roughness: spread of the neighbourhood about its mean, as a soft cost
    mean = ndimage.uniform_filter(filled, size=3, mode="nearest")
    spread = np.sqrt(np.maximum(ndimage.uniform_filter(filled ** 2, size=3, mode="nearest")
                                - mean ** 2, 0.0))
    roughness = np.clip(np.where(known, spread, 0.0) / cfg.roughness_m, 0.0, 1.0)
    lethal = step | slope | crowd
    clearance = ndimage.distance_transform_edt(~lethal) * res if lethal.any() \
        else np.full(lethal.shape, np.inf)
    return TraversabilityGrid(np.asarray(origin, float), res, lethal, ~known, roughness,
                              (span > cfg.curb_m) & ~lethal, clearance)


def plane_fit(height: np.ndarray, resolution: float, size: int = 5
              ) -> tuple[np.ndarray, np.ndarray]:
    """Per cell, the gradient magnitude of the least-squares plane over its size x size
    neighbourhood, and the RMS residual of the heights about that plane."""
    offsets = (np.arange(size) - size // 2) * resolution
    kx = np.repeat(offsets[:, None], size, axis=1)  # axis 0 is x
    ky = kx.T
    var = np.sum(kx ** 2)  # the same for both axes
    gx = ndimage.correlate(height, kx, mode="nearest") / var
    gy = ndimage.correlate(height, ky, mode="nearest") / var
    count = size * size
    mean = ndimage.uniform_filter(height, size=size, mode="nearest")
    mean_sq = ndimage.uniform_filter(height ** 2, size=size, mode="nearest")
    explained = (gx ** 2 + gy ** 2) * var / count
    residual = np.sqrt(np.maximum(mean_sq - mean ** 2 - explained, 0.0))
    return np.hypot(gx, gy), residual
