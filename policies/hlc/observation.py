"""Filling the HLC's observation layout (layout.py) for n robots, step by step at 10 Hz.

The same class serves the training environments (n in the thousands) and the mission runner
(n = 1), so that the policy sees the same vectors in training and on the robot. It keeps what
the observation remembers: the last scans, the position buffer with its visit counts, the
last waypoints and actions.
"""

import numpy as np
import torch
from tensordict import TensorDict

from policies.hlc import layout as L


def to_robot_frame(points: np.ndarray, xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(n, ..., 2) map-frame points -> robot frame of robots at (n, 2), (n,)."""
    extra = (1,) * (points.ndim - 2)
    d = points - xy.reshape(len(xy), *extra, 2)
    c, s = np.cos(yaw).reshape(-1, *extra), np.sin(yaw).reshape(-1, *extra)
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


class PositionBuffer:
    """The visited positions (map frame), one recorded every MEMORY_SPACING metres, newest
    first, with the number of HLC steps the robot spent near each (paper, "Observation")."""

    def __init__(self, n: int):
        self.xy = np.zeros((n, L.MEMORY_SIZE, 2))
        self.visits = np.zeros((n, L.MEMORY_SIZE))
        self.valid = np.zeros((n, L.MEMORY_SIZE), dtype=bool)

    def reset(self, ids: np.ndarray, xy: np.ndarray) -> None:
        self.xy[ids], self.visits[ids], self.valid[ids] = 0.0, 0.0, False
        self.xy[ids, 0], self.valid[ids, 0] = xy, True

    def update(self, xy: np.ndarray) -> None:
        # a new entry once the robot is MEMORY_SPACING from the newest one
        step = xy - self.xy[:, 0]
        moved = np.hypot(step[:, 0], step[:, 1]) >= L.MEMORY_SPACING
        if moved.any():
            for a in (self.xy, self.visits, self.valid):
                a[moved] = np.roll(a[moved], 1, axis=1)
            self.xy[moved, 0], self.visits[moved, 0], self.valid[moved, 0] = xy[moved], 0, True
        # this step is a visit of the nearest entry within the visit radius
        rel = self.xy - xy[:, None]
        d = np.where(self.valid, np.hypot(rel[..., 0], rel[..., 1]), np.inf)
        nearest = np.argmin(d, axis=1)
        near = d[np.arange(len(xy)), nearest] < L.MEMORY_VISIT_RADIUS
        self.visits[np.flatnonzero(near), nearest[near]] += 1

    def features(self, xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
        """(n, MEMORY_SIZE * MEMORY_FEATURES): robot-frame x, y, scaled visits, valid."""
        local = to_robot_frame(self.xy, xy, yaw)
        f = np.concatenate([local, self.visits[..., None] / L.VISIT_SCALE,
                            self.valid[..., None]], axis=2) * self.valid[..., None]
        return f.reshape(len(xy), -1)


def waypoint_features(wp: np.ndarray, xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(n, k, 2) map-frame waypoints -> (n, k, 3) robot-frame x, y and distance, a waypoint
    beyond WAYPOINT_RANGE seen at that range in its direction."""
    local = to_robot_frame(wp, xy, yaw)
    d = np.linalg.norm(local, axis=-1, keepdims=True)
    scale = np.minimum(1.0, L.WAYPOINT_RANGE / np.maximum(d, 1e-9))
    return np.concatenate([local * scale, np.minimum(d, L.WAYPOINT_RANGE)], axis=-1)


class HLCObserver:
    """Observation state of n robots; `observe` once per HLC step, then `record_action`."""

    def __init__(self, num_robots: int, memoryless: bool = False):
        n = self.num_robots = num_robots
        self.memoryless = memoryless
        self.scans = np.zeros((n, L.SCAN_DEPTH, L.SCAN_POINTS), dtype=np.float32)
        self.memory = PositionBuffer(n)
        self.waypoints = np.zeros((n, L.WAYPOINT_HISTORY, 2, 2))  # newest first, (wp1, wp2)
        self.actions = np.zeros((n, L.ACTION_HISTORY, L.NUM_ACTIONS))  # normalised
        self.fresh = np.ones(n, dtype=bool)  # no scan or waypoint since the reset

    def reset(self, ids, xy: np.ndarray, yaw: np.ndarray | None = None) -> None:
        """Robots `ids` start afresh at `xy` (their yaw does not enter the memory)."""
        ids = np.atleast_1d(np.asarray(ids))
        self.memory.reset(ids, np.asarray(xy, float).reshape(-1, 2))
        self.scans[ids] = 0.0
        self.actions[ids] = 0.0
        self.fresh[ids] = True

    def observe(self, scan: np.ndarray, xy: np.ndarray, yaw: np.ndarray, wp1: np.ndarray,
                wp2: np.ndarray, llc_hidden: np.ndarray | None = None,
                privileged: np.ndarray | None = None) -> TensorDict:
        n = self.num_robots
        xy, yaw = np.asarray(xy, float).reshape(n, 2), np.asarray(yaw, float).reshape(n)
        scan = np.clip(np.nan_to_num(np.asarray(scan, np.float32).reshape(n, -1)), *L.SCAN_CLIP)
        # the newest scan first; a reset robot sees its first scan as all three
        self.scans[:, 1:] = self.scans[:, :-1].copy()
        self.scans[:, 0] = scan
        self.scans[self.fresh] = scan[self.fresh, None]
        pair = np.stack([np.asarray(wp1, float).reshape(n, 2),
                         np.asarray(wp2, float).reshape(n, 2)], axis=1)
        self.waypoints[:, 1:] = self.waypoints[:, :-1].copy()
        self.waypoints[:, 0] = pair
        self.waypoints[self.fresh] = pair[self.fresh, None]
        self.fresh[:] = False
        self.memory.update(xy)
        memory = self.memory.features(xy, yaw)
        if self.memoryless:
            memory = np.zeros_like(memory)
        wps = waypoint_features(self.waypoints.reshape(n, -1, 2), xy, yaw).reshape(n, -1)
        state = np.concatenate([wps, self.actions.reshape(n, -1)], axis=1)
        hidden = np.zeros((n, L.LLC_HIDDEN)) if llc_hidden is None else llc_hidden
        groups = {"scan": self.scans.reshape(n, -1), "memory": memory, "state": state,
                  "llc_hidden": hidden,
                  "privileged": np.zeros((n, L.PRIVILEGED_SIZE)) if privileged is None
                  else privileged}
        return TensorDict({k: torch.as_tensor(np.asarray(v, np.float32)) for k, v in
                           groups.items()}, batch_size=[n])

    def record_action(self, commands: np.ndarray) -> None:
        self.actions[:, 1:] = self.actions[:, :-1].copy()
        self.actions[:, 0] = L.normalise_actions(np.asarray(commands).reshape(-1, 3))
