"""Height-scan layouts of the two policies: where the terrain is sampled, in the base frame.

Defined once here; the training environments fill them from simulated ground truth (with
noise) and the mission runner from the elevation map and the estimated pose. All layouts are
robot-yaw-aligned: an offset (dx, dy) is a point at base + Rz(yaw) @ (dx, dy) in the map
frame, ignoring roll and pitch (as Miki et al. 2022 sample the elevation map).

LLC wheel scan (Miki et al. 2022, "Learning robust perceptive locomotion"): concentric rings
around each wheel's ground projection, `LLC_RING_RADII` with `LLC_RING_POINTS` points each
(52 per wheel, 208 in all), wheels in `sim.robot.constants.WHEEL_JOINTS` order (LF, RF, LH,
RH), each ring starting at angle 0 (straight ahead) and going counter-clockwise.

HLC base scan (paper, "High-level Policy Details"): a grid reaching 3 m to the front and 1.5 m
to the sides and back, at `HLC_SCAN_RESOLUTION`; shape `HLC_SCAN_SHAPE` = (rows along x from
back to front, columns along y from right to left), flattened row-major. The policy sees the
current scan and those of 0.1 s and 0.2 s before (`HLC_SCAN_HISTORY_S`), newest first, each
sampled with the pose of its own time.
"""

from collections import deque

import numpy as np

LLC_RING_RADII = (0.08, 0.16, 0.26, 0.36, 0.48)  # m
LLC_RING_POINTS = (6, 8, 10, 12, 16)
LLC_POINTS_PER_WHEEL = sum(LLC_RING_POINTS)  # 52
LLC_NUM_WHEELS = 4

HLC_SCAN_FRONT = 3.0  # m ahead of the base
HLC_SCAN_BACK = 1.5  # m behind
HLC_SCAN_SIDE = 1.5  # m to the left and to the right
HLC_SCAN_RESOLUTION = 0.15  # m
HLC_SCAN_SHAPE = (round((HLC_SCAN_FRONT + HLC_SCAN_BACK) / HLC_SCAN_RESOLUTION) + 1,
                  round(2 * HLC_SCAN_SIDE / HLC_SCAN_RESOLUTION) + 1)  # (31, 21)
HLC_SCAN_HISTORY_S = (0.0, 0.1, 0.2)  # the current scan and two past ones, newest first


def ring_offsets(radii=LLC_RING_RADII, points=LLC_RING_POINTS) -> np.ndarray:
    """(sum(points), 2) offsets of concentric rings, inner ring first, each from angle 0
    counter-clockwise; by default the pattern around one wheel (52)."""
    rings = []
    for radius, count in zip(radii, points, strict=True):
        angles = np.arange(count) * (2 * np.pi / count)
        rings.append(radius * np.stack([np.cos(angles), np.sin(angles)], axis=1))
    return np.concatenate(rings)


def wheel_ring_offsets() -> np.ndarray:
    """(52, 2) offsets of the ring pattern around one wheel, inner ring first."""
    return ring_offsets()


def llc_wheel_scan_offsets(wheel_positions: np.ndarray) -> np.ndarray:
    """(4, 52, 2) base-frame sample points around the wheels.

    `wheel_positions`: (4, 2) or (4, 3) wheel centres in the (yaw-aligned) base frame, e.g.
    from `app.autonomy.odometry.WheelKinematics.wheel_centers` or the simulator.
    """
    centres = np.asarray(wheel_positions, dtype=float)[:, :2]
    return centres[:, None, :] + wheel_ring_offsets()[None, :, :]


def hlc_base_scan_offsets() -> np.ndarray:
    """(31 * 21, 2) base-frame sample points of the HLC scan, row-major over HLC_SCAN_SHAPE."""
    xs = np.linspace(-HLC_SCAN_BACK, HLC_SCAN_FRONT, HLC_SCAN_SHAPE[0])
    ys = np.linspace(-HLC_SCAN_SIDE, HLC_SCAN_SIDE, HLC_SCAN_SHAPE[1])
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    return np.stack([gx.ravel(), gy.ravel()], axis=1)


def to_map_frame(offsets: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Base-frame (..., 2) offsets -> map-frame (..., 2) points for a base at (x, y, yaw)."""
    c, s = np.cos(yaw), np.sin(yaw)
    off = np.asarray(offsets, dtype=float)
    return np.stack([x + c * off[..., 0] - s * off[..., 1],
                     y + s * off[..., 0] + c * off[..., 1]], axis=-1)


class ScanHistory:
    """The HLC's scan input: the latest scans at HLC rate, stacked newest first.

    Push one scan per HLC step (0.1 s); before enough scans exist the oldest is repeated.
    """

    def __init__(self, depth: int = len(HLC_SCAN_HISTORY_S)):
        self.scans: deque[np.ndarray] = deque(maxlen=depth)

    def push(self, scan: np.ndarray) -> np.ndarray:
        if not self.scans:
            self.scans.extend([scan] * self.scans.maxlen)
        else:
            self.scans.appendleft(scan)
        return self.stacked()

    def stacked(self) -> np.ndarray:
        return np.stack(list(self.scans))


def layout_metadata() -> dict:
    """The layout as plain data, stored with checkpoints so that a mismatch is refused."""
    return {"llc_ring_radii": list(LLC_RING_RADII), "llc_ring_points": list(LLC_RING_POINTS),
            "hlc_scan_front": HLC_SCAN_FRONT, "hlc_scan_back": HLC_SCAN_BACK,
            "hlc_scan_side": HLC_SCAN_SIDE, "hlc_scan_resolution": HLC_SCAN_RESOLUTION,
            "hlc_scan_shape": list(HLC_SCAN_SHAPE), "hlc_scan_history_s": list(HLC_SCAN_HISTORY_S)}
