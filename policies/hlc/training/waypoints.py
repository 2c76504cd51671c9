"""Anchor pursuit for n training robots at once: WP1 and WP2 along each robot's graph path.

The rule of app/autonomy/anchor_pursuit.py (paper, Supplementary "Waypoint Selection"), with
the episode's look-ahead distance (U[5, 20] m, "Using Navigation Graphs for RL") in place of
the mission runner's 3 m: the path's anchors are its corners (collinear graph nodes dropped, so
that a long straight corridor is one segment); the next anchor is WP1 when it is closer than
the look-ahead, else WP1 lies the look-ahead further along the path than the robot's
projection, never beyond the anchor; WP2 is the next such point. An anchor is passed once the
robot has come within REACH_RADIUS of it. A test checks the two implementations agree.
"""

import numpy as np

REACH_RADIUS = 1.0  # m


def corners(points: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """(k, 2) path -> its first point, the points where it turns, and its last point."""
    p = np.asarray(points, float)
    if len(p) <= 2:
        return p
    a, b = p[1:-1] - p[:-2], p[2:] - p[1:-1]
    turns = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]) > tol * np.maximum(
        np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1), tol)
    return np.concatenate([p[:1], p[1:-1][turns], p[-1:]])


class PathTracker:
    """Anchors of n robots' paths, padded to a common length (the last anchor repeated)."""

    def __init__(self, num_robots: int, max_anchors: int = 32):
        self.anchors = np.zeros((num_robots, max_anchors, 2))
        self.last = np.zeros(num_robots, dtype=int)
        self.next = np.zeros(num_robots, dtype=int)
        self.lookahead = np.full(num_robots, 5.0)

    def set_paths(self, ids, paths: list[np.ndarray], lookahead: np.ndarray,
                  start_xy: np.ndarray | None = None) -> None:
        """A new path per robot in `ids`; the robot starts at or near the path's first point."""
        m = self.anchors.shape[1]
        for j, (i, path) in enumerate(zip(np.atleast_1d(ids), paths, strict=True)):
            a = corners(path)[:m]
            self.anchors[i, :len(a)], self.anchors[i, len(a):] = a, a[-1]
            self.last[i] = len(a) - 1
            self.next[i] = 0
            if start_xy is not None and len(a) > 1 and _projection(
                    a[0], a[1], np.asarray(start_xy[j], float)) > 0.0:
                self.next[i] = 1  # already past the first anchor along the first segment
        self.lookahead[np.atleast_1d(ids)] = lookahead

    def final(self) -> np.ndarray:
        return self.anchors[np.arange(len(self.last)), self.last]

    def update(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(n, 2) positions -> WP1, WP2 (n, 2) each, after moving past reached anchors."""
        rows = np.arange(len(xy))
        while True:
            d = np.linalg.norm(self.anchors[rows, self.next] - xy, axis=1)
            passing = (self.next < self.last) & (d < REACH_RADIUS)
            if not passing.any():
                break
            self.next[passing] += 1
        k, L = self.next, self.lookahead
        anchor = self.anchors[rows, k]
        after = self.anchors[rows, np.minimum(k + 1, self.last)]
        previous = self.anchors[rows, np.maximum(k - 1, 0)]
        d = np.linalg.norm(anchor - xy, axis=1)
        close = (k == 0) | (d < L)
        # the next anchor is close: it is WP1, and WP2 lies L beyond it (or is it, at the end)
        wp1_close = anchor
        wp2_close = np.where((k == self.last)[:, None], anchor, _along(anchor, after, L))
        # else: L and 2 L beyond the projection onto the current segment, stopping at the anchor
        s = _projection(previous, anchor, xy)
        wp1_far = _along(previous, anchor, s + L)
        wp2_far = _along(previous, anchor, s + 2 * L)
        wp1 = np.where(close[:, None], wp1_close, wp1_far)
        wp2 = np.where(close[:, None], wp2_close, wp2_far)
        return wp1, wp2


def _projection(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Arc length of p's projection onto segment a -> b, clamped to it."""
    ab = b - a
    length = np.linalg.norm(ab, axis=-1)
    t = np.sum((p - a) * ab, axis=-1) / np.maximum(length, 1e-12)
    return np.clip(t, 0.0, length)


def _along(a: np.ndarray, b: np.ndarray, s) -> np.ndarray:
    """The point s along segment a -> b, stopping at b."""
    ab = b - a
    length = np.linalg.norm(ab, axis=-1, keepdims=True)
    frac = np.clip(np.asarray(s)[..., None] / np.maximum(length, 1e-12), 0.0, 1.0)
    return np.where(length > 0, a + ab * frac, b)
