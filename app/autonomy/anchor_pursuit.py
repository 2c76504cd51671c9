"""Anchor pursuit: the two waypoints (WP1, WP2) the navigation policy follows along a route.

From the paper's Supplementary "Waypoint Selection": if the next node of the path is less than
3 m from the robot, it is the waypoint; otherwise the robot's position is projected onto the
path and the waypoint lies 3 m further along it. The nodes ("anchors") are never skipped: a
look-ahead point stops at the next node, and the tracker moves on to the following node only
once the robot has come within `reach_radius` of it. WP2 is the next such point after WP1 (3 m
further, again stopping at a node). At the end of the route both waypoints are the last node.

Progress is reported in the spirit of Nav2's route tracking feedback: the edge being followed,
the next node, the distance left and the ETA.
"""

import math
from dataclasses import dataclass

import numpy as np

from app.autonomy.routing import Route


@dataclass(frozen=True)
class Waypoints:
    """WP1 and WP2 in the map frame; `wp1_is_node` when WP1 is the next anchor itself."""

    wp1: tuple[float, float]
    wp2: tuple[float, float]
    wp1_is_node: bool


@dataclass(frozen=True)
class RouteProgress:
    current_edge: int | None
    """Edge being followed; None while heading for the route's first node."""
    next_node: int
    next_index: int
    """Index of `next_node` in the route's node list."""
    distance_remaining_m: float
    eta_s: float
    finished: bool


class AnchorPursuit:
    """Tracks one route; call `update` with the robot's estimated position at each tick."""

    def __init__(self, route: Route, lookahead: float = 3.0, anchor_radius: float = 3.0,
                 reach_radius: float = 1.0, goal_radius: float = 0.5, speed_mps: float = 1.5,
                 start: tuple[float, float] | None = None):
        self.route = route
        self.points = np.asarray(route.points, dtype=float).reshape(-1, 2)
        self.lookahead = lookahead
        self.anchor_radius = anchor_radius
        self.reach_radius = reach_radius
        self.goal_radius = goal_radius
        self.speed_mps = speed_mps
        seg = np.diff(self.points, axis=0)
        self.seg_length = np.hypot(seg[:, 0], seg[:, 1])
        # Length of the route from node i to its end.
        self.tail_length = np.concatenate([np.cumsum(self.seg_length[::-1])[::-1], [0.0]])
        self.next_index = 0
        if start is not None and len(self.points) > 1 and self._beyond_first_node(start):
            self.next_index = 1

    @property
    def last(self) -> int:
        return len(self.points) - 1

    def update(self, position: tuple[float, float]) -> tuple[Waypoints, RouteProgress]:
        p = np.asarray(position, dtype=float)
        # Move on past every anchor the robot has reached.
        while self.next_index < self.last and self._distance(p, self.next_index) < \
                self.reach_radius:
            self.next_index += 1
        k = self.next_index
        finished = k == self.last and self._distance(p, k) < self.goal_radius
        waypoints = self._waypoints(p, k)
        remaining = self._distance(p, k) + self.tail_length[k]
        eta = self._time_left(p, k) if not finished else 0.0
        edge = self.route.edges[k - 1] if k >= 1 else None
        progress = RouteProgress(edge, self.route.nodes[k], k, 0.0 if finished else remaining,
                                 eta, finished)
        return waypoints, progress

    def _waypoints(self, p: np.ndarray, k: int) -> Waypoints:
        if k == 0 or self._distance(p, k) < self.anchor_radius:
            # The next anchor is close (or there is no path behind us): it is WP1.
            wp1 = self.points[k]
            wp2 = self.points[k] if k == self.last else self._along(k, self.lookahead)
            return Waypoints(_pt(wp1), _pt(wp2), True)
        # Project onto the current segment and look ahead, never beyond the anchor.
        s = self._project(p, k - 1)
        wp1 = self._along(k - 1, s + self.lookahead)
        wp2 = self._along(k - 1, s + 2 * self.lookahead)
        return Waypoints(_pt(wp1), _pt(wp2), False)

    def _project(self, p: np.ndarray, i: int) -> float:
        """Arc length of p's projection onto segment i (clamped to the segment)."""
        length = self.seg_length[i]
        if length == 0:
            return 0.0
        direction = (self.points[i + 1] - self.points[i]) / length
        return float(np.clip(np.dot(p - self.points[i], direction), 0.0, length))

    def _along(self, i: int, s: float) -> np.ndarray:
        """The point s metres along segment i, stopping at its end node."""
        length = self.seg_length[i]
        if length == 0 or s >= length:
            return self.points[i + 1]
        return self.points[i] + (self.points[i + 1] - self.points[i]) * (s / length)

    def _distance(self, p: np.ndarray, i: int) -> float:
        return float(math.hypot(*(self.points[i] - p)))

    def _time_left(self, p: np.ndarray, k: int) -> float:
        """ETA: to the next node at the current edge's speed limit, then the remaining edges."""
        times = self.route.edge_unit_times
        ratio = times[k - 1] / self.seg_length[k - 1] if k >= 1 and self.seg_length[k - 1] else 1
        return (self._distance(p, k) * ratio + float(sum(times[k:]))) / self.speed_mps

    def _beyond_first_node(self, start: tuple[float, float]) -> bool:
        """Whether a robot starting here is already past node 0 along the first edge."""
        return self._project(np.asarray(start, dtype=float), 0) > 0.0


def to_robot_frame(point: tuple[float, float], x: float, y: float,
                   yaw: float) -> tuple[float, float]:
    """A map-frame point in the robot's base frame (x forward, y left)."""
    dx, dy = point[0] - x, point[1] - y
    c, s = math.cos(yaw), math.sin(yaw)
    return c * dx + s * dy, -s * dx + c * dy


def _pt(a: np.ndarray) -> tuple[float, float]:
    return float(a[0]), float(a[1])
