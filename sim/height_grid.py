"""Height grids: heights sampled on a regular grid, looked up at map points (no ray casts)."""

import numpy as np


def bilinear(heights: np.ndarray, origin: np.ndarray, resolution: float,
             xy: np.ndarray) -> np.ndarray:
    """Bilinear height at (..., 2) map points of a grid whose sample [i, j] lies at
    origin + (i + 0.5, j + 0.5) * resolution; beyond the grid, its edge samples."""
    g = (np.asarray(xy, float) - origin) / resolution - 0.5
    nx, ny = heights.shape
    i0 = np.clip(np.floor(g[..., 0]).astype(int), 0, nx - 2)
    j0 = np.clip(np.floor(g[..., 1]).astype(int), 0, ny - 2)
    fx = np.clip(g[..., 0] - i0, 0, 1)
    fy = np.clip(g[..., 1] - j0, 0, 1)
    h = heights
    return ((1 - fx) * (1 - fy) * h[i0, j0] + fx * (1 - fy) * h[i0 + 1, j0]
            + (1 - fx) * fy * h[i0, j0 + 1] + fx * fy * h[i0 + 1, j0 + 1])
