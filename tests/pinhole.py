"""The browser tests' view of viser's camera: where a map point shows on the page."""

import math

import numpy as np

VISER_FOV = math.radians(75.0)  # viser's default vertical field of view


def to_pixel(point, camera: np.ndarray, look_at: np.ndarray, viewport: tuple[int, int],
             fov: float = VISER_FOV) -> tuple[float, float]:
    """Pixel (x right, y down) of a 3-D map point for a pinhole camera at `camera` looking at
    `look_at`, z up, in a `viewport` (width, height) with vertical field of view `fov`."""
    forward = (look_at - camera) / np.linalg.norm(look_at - camera)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    rel = np.asarray(point, dtype=float) - camera
    depth = rel @ forward
    w, h = viewport
    t = math.tan(fov / 2)
    x, y = rel @ right / (depth * t * w / h), rel @ up / (depth * t)
    return (x + 1) / 2 * w, (1 - y) / 2 * h
