"""Robot-centric elevation map (after elevation_mapping_cupy, Miki et al. 2022).

A square grid in the map frame, axis-aligned, centred on the robot and shifted by whole cells
as it moves, with three layers: height, height variance and the time of the last update.
Each update bins the points of the dome LiDARs (already in the map frame, placed with the
estimated pose): per cell, the mean height of the points within `top_band` of the highest
supported point (the terrain's top surface, not a wall's foot; "supported": with at least
`min_support` points of the cell within `top_band` below it, so that the few range-noise
points a nearby wall spills into a ground cell do not raise it) is one measurement, whose
variance follows the range and the number of points. It is fused into the cell with a
scalar Kalman update, or replaces the cell when they disagree beyond `outlier_gate` sigmas
(something moved). Points above the base by more than `max_height_above_base` (ceilings,
canopies) are left out.
Sampling reads the height at map-frame points, for the policies' scan layouts.
"""

import time

import numpy as np
from kiss_icp.preprocess import Preprocessor
from pydantic import BaseModel

from policies.observations import to_map_frame


class ElevationMapConfig(BaseModel):
    length: float = 8.0
    """m: side of the square map."""
    resolution: float = 0.05
    """m: cell size."""
    range_noise: float = 0.02
    """m: height noise of one point near the sensor..."""
    range_noise_per_m: float = 0.003
    """m: ...growing with range, per metre (beam divergence, angular error)."""
    pose_variance: float = 1e-4
    """m^2: height uncertainty of the placed points from the pose estimate."""
    process_noise: float = 1e-4
    """m^2/s: variance every cell gains per second (drift of the pose estimate)."""
    max_variance: float = 0.1
    """m^2: cells this uncertain are cleared."""
    outlier_gate: float = 4.0
    """sigmas: a measurement this far from a cell replaces it instead of being fused."""
    top_band: float = 0.08
    """m: per cell, points this close below the highest supported one are averaged."""
    min_support: int = 3
    """points (itself included) within `top_band` below a point for it to define the top;
    cells with fewer points in a sweep use their highest point."""
    max_height_above_base: float = 1.2
    """m: points higher than this above the base are ignored (ceilings, canopies)."""
    max_range: float = 6.0
    """m: points farther from their sensor are ignored (the map is 8 m wide)."""


class ElevationMap:
    """Height, variance and last-update time on a robot-centred grid."""

    def __init__(self, config: ElevationMapConfig | None = None):
        self.config = cfg = config or ElevationMapConfig()
        self.size = int(round(cfg.length / cfg.resolution))
        self.height = np.full((self.size, self.size), np.nan)
        self.variance = np.full((self.size, self.size), np.inf)
        self.stamp = np.full((self.size, self.size), np.nan)
        self.center = np.zeros(2, dtype=np.int64)  # cell index (map frame) of the grid centre
        self.last_stamp: float | None = None
        self.update_ms = 0.0
        self._deskew = Preprocessor(cfg.max_range, 0.0, True, 1)

    def snapshot(self) -> "ElevationMap":
        """A copy of the layers that later updates leave untouched (for readers in another
        thread than the one that updates)."""
        copy = object.__new__(ElevationMap)
        copy.config, copy.size, copy.center = self.config, self.size, self.center.copy()
        copy.height, copy.variance = self.height.copy(), self.variance.copy()
        copy.stamp, copy.last_stamp, copy.update_ms = self.stamp.copy(), self.last_stamp, 0.0
        return copy

    @property
    def origin(self) -> np.ndarray:
        """Map-frame (x, y) of the corner of cell (0, 0)."""
        return (self.center - self.size // 2) * self.config.resolution

    def cell_centers(self) -> np.ndarray:
        """(size, size, 2) map-frame centres; axis 0 along x, axis 1 along y."""
        ticks = np.arange(self.size) * self.config.resolution + self.config.resolution / 2
        gx, gy = np.meshgrid(self.origin[0] + ticks, self.origin[1] + ticks, indexing="ij")
        return np.stack([gx, gy], axis=-1)

    def move_to(self, x: float, y: float) -> None:
        """Re-centre on (x, y), shifting the layers by whole cells; new cells are unknown."""
        target = np.floor(np.array([x, y]) / self.config.resolution).astype(np.int64)
        shift = target - self.center
        if not shift.any():
            return
        for layer, empty in ((self.height, np.nan), (self.variance, np.inf),
                             (self.stamp, np.nan)):
            _shift(layer, -shift, empty)
        self.center = target

    def update_scan(self, points: np.ndarray, timestamps: np.ndarray, sensor_pose: np.ndarray,
                    motion: np.ndarray, base_position: np.ndarray, stamp: float) -> None:
        """Fuse one LiDAR sweep given in the sensor frame with per-point times.

        `sensor_pose`: (4, 4) map <- sensor at the end of the sweep (estimated pose x mount);
        `motion`: (4, 4) sensor motion over the sweep (from odometry), to deskew it.
        """
        start = time.perf_counter()
        local = self._deskew.preprocess(points, timestamps, motion)
        placed = local @ sensor_pose[:3, :3].T + sensor_pose[:3, 3]
        self.update(placed, sensor_pose[:3, 3], base_position, stamp)
        self.update_ms = (time.perf_counter() - start) * 1e3

    def update(self, points: np.ndarray, sensor_origins: np.ndarray, base_position: np.ndarray,
               stamp: float) -> None:
        """Fuse map-frame points (N, 3) seen from `sensor_origins` ((N, 3) or (3,))."""
        cfg, start = self.config, time.perf_counter()
        # Re-centre on the robot, and age every cell since the last update
        self.move_to(base_position[0], base_position[1])
        if self.last_stamp is not None:
            self.variance += cfg.process_noise * max(stamp - self.last_stamp, 0.0)
        self.last_stamp = stamp
        # Drop points above the height limit and outside the grid
        ij = np.floor((points[:, :2] - self.origin) / cfg.resolution).astype(np.int64)
        keep = ((ij >= 0) & (ij < self.size)).all(axis=1)
        keep &= points[:, 2] <= base_position[2] + cfg.max_height_above_base
        ij, z = ij[keep], points[keep, 2]
        ranges = np.linalg.norm(points[keep] - np.broadcast_to(sensor_origins, points.shape)[keep],
                                axis=1)
        cell = ij[:, 0] * self.size + ij[:, 1]
        # Per cell: the top surface, the mean of the points near the highest supported one
        top = _supported_top(cell, z, self.size * self.size, cfg.top_band, cfg.min_support)
        near_top = (z >= top[cell] - cfg.top_band) & (z <= top[cell])
        cell, z, ranges = cell[near_top], z[near_top], ranges[near_top]
        count = np.bincount(cell, minlength=top.size)
        seen = np.flatnonzero(count)
        n = count[seen]
        measured = np.bincount(cell, z, minlength=top.size)[seen] / n
        point_var = (cfg.range_noise + cfg.range_noise_per_m * ranges) ** 2
        measured_var = np.bincount(cell, point_var, minlength=top.size)[seen] / n ** 2 \
            + cfg.pose_variance
        # Kalman fusion; disagreements beyond the gate (or unknown cells) take the measurement
        h, v = self.height.ravel(), self.variance.ravel()
        prior_h, prior_v = h[seen], v[seen]
        fresh = ~np.isfinite(prior_h) | (np.abs(measured - prior_h) >
                                         cfg.outlier_gate * np.sqrt(prior_v + measured_var))
        prior_v = np.where(fresh, 0.0, prior_v)
        gain = np.where(fresh, 1.0, prior_v / (prior_v + measured_var))
        h[seen] = np.where(fresh, measured, prior_h + gain * (measured - prior_h))
        v[seen] = np.where(fresh, measured_var, (1.0 - gain) * prior_v)
        self.stamp.ravel()[seen] = stamp
        # Forget cells grown too uncertain
        stale = v > cfg.max_variance
        h[stale], v[stale] = np.nan, np.inf
        self.update_ms = (time.perf_counter() - start) * 1e3

    def sample(self, xy: np.ndarray, fill: float = np.nan) -> np.ndarray:
        """Heights at map-frame points (..., 2): the cell they fall in; `fill` where unknown."""
        xy = np.asarray(xy, dtype=float)
        ij = np.floor((xy - self.origin) / self.config.resolution).astype(np.int64)
        inside = ((ij >= 0) & (ij < self.size)).all(axis=-1)
        out = np.full(xy.shape[:-1], fill, dtype=float)
        values = self.height[ij[inside][:, 0], ij[inside][:, 1]]
        out[inside] = np.where(np.isfinite(values), values, fill)
        return out

    def sample_layout(self, offsets: np.ndarray, x: float, y: float, yaw: float,
                      fill: float = np.nan) -> np.ndarray:
        """Heights at a policy layout's base-frame offsets (see `policies.observations`)."""
        return self.sample(to_map_frame(offsets, x, y, yaw), fill)


def _supported_top(cell: np.ndarray, z: np.ndarray, num_cells: int, band: float,
                   min_support: int) -> np.ndarray:
    """Per cell, the highest z with at least `min_support` of the cell's points within `band`
    below it (itself included); the highest z where the cell has fewer points than that."""
    top = np.full(num_cells, -np.inf)
    if not len(z):
        return top
    # one sort key: cell, then height (cells 1e4 m apart, more than any height span)
    key = cell * 1e4 + (z - z.min())
    order = np.argsort(key)
    key, c, h = key[order], cell[order], z[order]
    support = np.arange(len(key)) - np.searchsorted(key, key - band) + 1
    count = np.bincount(c, minlength=num_cells)
    ok = (support >= min_support) | (count[c] < min_support)
    np.maximum.at(top, c[ok], h[ok])
    # cells whose points are all unsupported (scattered): their highest point
    scattered = np.isinf(top) & (count > 0)
    if scattered.any():
        pick = scattered[c]
        np.maximum.at(top, c[pick], h[pick])
    return top


def _shift(layer: np.ndarray, shift: np.ndarray, empty: float) -> None:
    """Shift a 2-D layer in place by whole cells; what comes in is `empty`."""
    size = layer.shape[0]
    if np.abs(shift).max() >= size:
        layer[:] = empty
        return
    rolled = np.roll(layer, tuple(int(s) for s in shift), axis=(0, 1))
    for axis, s in enumerate(shift):
        index = [slice(None), slice(None)]
        index[axis] = slice(0, s) if s > 0 else slice(size + s, size)
        if s:
            rolled[tuple(index)] = empty
    layer[:] = rolled
