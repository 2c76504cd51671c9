"""`planner`: the conventional navigator (the baseline the paper compares its HLC against).

At a few Hz: judge the elevation map (`traversability.assess`), search the cheapest 8-connected
path on that grid from the robot to WP1 (Dijkstra in C on a sparse graph; cells near obstacles,
rough or unknown cost more, lethal cells cost `LETHAL`). Every tick: follow the path with
regulated pure pursuit (Macenski et al. 2023): a look-ahead point that grows with speed, the
speed limited by the curvature to that point, by the clearance along the path, over curbs and
near the final goal, with bounded acceleration; turning on the spot when the way lies behind.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from app.autonomy.navigator import NavigatorInput, NavigatorOutput, clip_command
from app.autonomy.people_buffer import PeopleBuffer
from app.autonomy.traversability import TraversabilityConfig, TraversabilityGrid, assess

LETHAL = 500.0
_MOVES = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1))


@dataclass(frozen=True)
class PlannerConfig:
    traversability: TraversabilityConfig = TraversabilityConfig()
    replan_every: int = 2
    """ticks between two searches (5 Hz at the 10 Hz loop)."""
    people_margin: float = 0.4
    """m added around the people buffer (lethal): the footprint's corners (0.57 m from its
    centre) stay 0.5 m clear of a person, with the detector's noise and 0.1 s of lag."""
    robot_radius: float = 0.33
    """m: the footprint's inscribed radius; closer to an obstacle is lethal."""
    inflation: float = 0.9
    """m: clearance below which a cell costs more (the cost grows towards the robot radius)."""
    clearance_weight: float = 4.0
    roughness_weight: float = 1.0
    unknown_weight: float = 0.5
    goal_tolerance: float = 1.0
    """m: if WP1 itself is lethal, the best safe cell this close to it is the goal."""
    cruise_speed: float = 1.8
    curb_speed: float = 1.4
    """m/s over a curb or step ahead."""
    min_speed: float = 0.3
    regulated_radius: float = 1.5
    """m: turning radii below this slow the robot proportionally."""
    min_lookahead: float = 0.8
    max_lookahead: float = 2.5
    lookahead_time: float = 1.0
    """s of travel to the look-ahead point."""
    rotate_threshold: float = math.radians(60)
    """heading error beyond which the robot turns on the spot."""
    max_yaw_rate: float = 1.2
    yaw_deadband: float = 0.03
    """rad/s: smaller yaw-rate commands are dropped (heading error is corrected later)."""
    yaw_smoothing: float = 0.5
    """first-order filter of the yaw-rate command: the share of the new value per tick."""
    acceleration: float = 1.2
    deceleration: float = 2.0
    """m/s^2: command change per tick, up and down."""
    goal_deceleration: float = 0.8
    """m/s^2 used to approach the final goal."""


class PlannerNavigator:
    name = "planner"

    def __init__(self, config: PlannerConfig | None = None):
        self.config = config or PlannerConfig()
        self.reset()

    def reset(self) -> None:
        self.path = np.zeros((0, 2))
        self.blocked = False
        self.grid: TraversabilityGrid | None = None
        self.ticks = 0
        self.command = np.zeros(3)

    def step(self, nav: NavigatorInput) -> NavigatorOutput:
        cfg = self.config
        x, y, yaw = nav.xy_yaw
        # Re-plan on the current map every few ticks
        if self.ticks % cfg.replan_every == 0 or not len(self.path):
            self.grid = self._traversability(nav)
            self.path, self.blocked = plan_path(self.grid, (x, y), nav.waypoints.wp1, cfg)
        self.ticks += 1
        if self.blocked or not len(self.path):
            self.command = np.zeros(3)
            return NavigatorOutput(self.command, True, self.path)
        # Follow: the path to WP1, continued to WP2 so that the robot does not slow at WP1
        track = self.path if nav.final else np.vstack([self.path, nav.waypoints.wp2])
        self.command = self._pursue(track, x, y, yaw, nav)
        return NavigatorOutput(self.command, False, self.path)

    def _traversability(self, nav: NavigatorInput) -> TraversabilityGrid:
        emap = nav.elevation
        people = people_mask(nav.people, emap.cell_centers(), nav.t, self.config.people_margin)
        return assess(emap.height, emap.origin, emap.config.resolution, people,
                      self.config.traversability)

    def _pursue(self, track: np.ndarray, x: float, y: float, yaw: float,
                nav: NavigatorInput) -> np.ndarray:
        cfg = self.config
        speed = float(np.hypot(*self.command[:2]))
        lookahead = np.clip(cfg.lookahead_time * max(speed, nav.speed), cfg.min_lookahead,
                            cfg.max_lookahead)
        goal_distance = math.hypot(track[-1, 0] - x, track[-1, 1] - y)
        target = lookahead_point(track, np.array([x, y]), lookahead)
        dx, dy = target[0] - x, target[1] - y
        local_x = math.cos(yaw) * dx + math.sin(yaw) * dy
        local_y = -math.sin(yaw) * dx + math.cos(yaw) * dy
        heading = math.atan2(local_y, local_x)
        distance = max(math.hypot(local_x, local_y), 1e-3)
        if abs(heading) > cfg.rotate_threshold:
            # The way lies to the side or behind: turn on the spot
            v = 0.0
            omega = math.copysign(min(cfg.max_yaw_rate, 2.0 * abs(heading)), heading)
        else:
            curvature = 2.0 * local_y / distance ** 2
            v = cfg.cruise_speed
            # Regulate: curvature, clearance along the path, curbs ahead, the final goal
            radius = 1.0 / max(abs(curvature), 1e-6)
            v *= min(1.0, radius / cfg.regulated_radius)
            v *= self._clearance_factor(track, np.array([x, y]))
            if self._curb_ahead(track, np.array([x, y])):
                v = min(v, cfg.curb_speed)
            if nav.final:
                v = min(v, math.sqrt(2 * cfg.goal_deceleration * max(goal_distance - 0.1, 0)))
            v = max(v, cfg.min_speed) if goal_distance > 0.3 or not nav.final else v
            omega = float(np.clip(v * curvature, -cfg.max_yaw_rate, cfg.max_yaw_rate))
            if abs(omega) < cfg.yaw_deadband:  # below it the LLC hardly turns, and trots
                omega = 0.0
            if abs(v * curvature) > cfg.max_yaw_rate:  # keep on the arc: slow with the turn
                v = cfg.max_yaw_rate / abs(curvature)
        # Bounded acceleration of the forward command
        dv = v - self.command[0]
        limit = (cfg.acceleration if dv > 0 else cfg.deceleration) * 0.1
        v = self.command[0] + float(np.clip(dv, -limit, limit))
        omega = self.command[2] + cfg.yaw_smoothing * (omega - self.command[2])
        return clip_command([v, 0.0, omega])

    def _clearance_factor(self, track: np.ndarray, p: np.ndarray) -> float:
        cfg, grid = self.config, self.grid
        ahead = _points_ahead(track, p, 1.5)
        cells = [grid.cell_of(q) for q in ahead if grid.contains(q)]
        if not cells:
            return 1.0
        clearance = min(float(grid.clearance[c]) for c in cells)
        return float(np.clip((clearance - cfg.robot_radius) / (cfg.inflation - cfg.robot_radius),
                             0.35, 1.0))

    def _curb_ahead(self, track: np.ndarray, p: np.ndarray) -> bool:
        grid = self.grid
        ahead = _points_ahead(track, p, 2.0)
        return any(grid.curb[grid.cell_of(q)] for q in ahead if grid.contains(q))


def people_mask(people: PeopleBuffer, centres: np.ndarray, t: float, margin: float
                ) -> np.ndarray:
    """Cells within the buffer's radius + `margin` of a person still held by the buffer."""
    radius = people.config.radius + margin
    mask = np.zeros(centres.shape[:-1], bool)
    for track in people.tracks:
        if people.weight(track, t) > 0.0:
            mask |= np.hypot(centres[..., 0] - track.xy[0], centres[..., 1] - track.xy[1]) \
                <= radius
    return mask


def plan_path(grid: TraversabilityGrid, start, goal, cfg: PlannerConfig
              ) -> tuple[np.ndarray, bool]:
    """Cheapest path of cell centres (map frame) from start towards goal; `blocked` when
    every way to the goal crosses lethal cells."""
    n = grid.lethal.shape[0]
    cost = cell_costs(grid, cfg)
    s = grid.cell_of(start)
    # The robot may stand inside the inflation (it got there): let it drive out
    ii, jj = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    near_start = np.hypot(ii - s[0], jj - s[1]) * grid.resolution <= cfg.robot_radius
    cost[near_start] = np.minimum(cost[near_start], 1.0 + cfg.clearance_weight)
    dist, pred = dijkstra(grid_graph(cost, grid.resolution), indices=s[0] * n + s[1],
                          return_predecessors=True)
    goal_xy = np.asarray(goal, float)
    if not grid.contains(goal_xy):  # WP1 beyond the map: aim at its edge on the way there
        goal_xy = _into_grid(grid, np.asarray(start, float), goal_xy)
    g = grid.cell_of(goal_xy)
    target = g[0] * n + g[1]
    if cost[g] >= LETHAL:
        # WP1 itself is lethal: the cheapest safe cell close enough to it
        close = (np.hypot(ii - g[0], jj - g[1]) * grid.resolution <= cfg.goal_tolerance) \
            & (cost < LETHAL) & np.isfinite(dist.reshape(n, n))
        if not close.any():
            return np.zeros((0, 2)), True
        target = int(np.flatnonzero(close.ravel())[np.argmin(dist[close.ravel()])])
    if not np.isfinite(dist[target]) or dist[target] >= LETHAL:
        return np.zeros((0, 2)), True
    cells = [target]
    while cells[-1] != s[0] * n + s[1]:
        cells.append(int(pred[cells[-1]]))
    cells = np.array(cells[::-1])
    ij = shortcut(np.stack([cells // n, cells % n], axis=1), cost)
    return grid.center_of(ij), False


def shortcut(ij: np.ndarray, cost: np.ndarray) -> np.ndarray:
    """String pulling: from each kept cell, the farthest later cell of the path reachable in a
    straight line through cells no costlier than the path's own between the two (so that the
    8-connected staircase becomes straight segments, and no corner is cut into the inflation)."""
    path_cost = cost[ij[:, 0], ij[:, 1]]
    kept, i = [0], 0
    while i < len(ij) - 1:
        j = len(ij) - 1
        while j > i + 1:
            steps = int(np.ceil(2 * np.abs(ij[j] - ij[i]).max())) + 1
            line = np.rint(ij[i] + np.linspace(0, 1, steps)[:, None] * (ij[j] - ij[i])).astype(int)
            if cost[line[:, 0], line[:, 1]].max() <= path_cost[i:j + 1].max() + 1e-9:
                break
            j -= 1
        kept.append(j)
        i = j
    return ij[kept]


def cell_costs(grid: TraversabilityGrid, cfg: PlannerConfig) -> np.ndarray:
    """Cost per metre of entering each cell."""
    soft = np.clip((cfg.inflation - grid.clearance) / (cfg.inflation - cfg.robot_radius),
                   0.0, 1.0)
    cost = 1.0 + cfg.clearance_weight * soft ** 2 + cfg.roughness_weight * grid.roughness \
        + cfg.unknown_weight * grid.unknown
    cost[grid.lethal | (grid.clearance < cfg.robot_radius)] = LETHAL
    return cost


def grid_graph(cost: np.ndarray, resolution: float) -> csr_matrix:
    """8-connected directed graph of the cells; an edge costs its length x the mean of its
    two cells' costs."""
    n = cost.shape[0]
    index = np.arange(n * n).reshape(n, n)
    rows, cols, weights = [], [], []
    for di, dj in _MOVES:
        src = index[max(0, -di):n - max(0, di), max(0, -dj):n - max(0, dj)]
        dst = index[max(0, di):n - max(0, -di), max(0, dj):n - max(0, -dj)]
        length = resolution * math.hypot(di, dj)
        rows.append(src.ravel())
        cols.append(dst.ravel())
        weights.append(length * 0.5 * (cost.ravel()[src.ravel()] + cost.ravel()[dst.ravel()]))
    return csr_matrix((np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n * n, n * n))


def lookahead_point(track: np.ndarray, p: np.ndarray, distance: float) -> np.ndarray:
    """The point `distance` along the track beyond p's projection onto it (its end at most)."""
    seg = np.diff(track, axis=0)
    if not len(seg):
        return track[-1]
    lengths = np.hypot(seg[:, 0], seg[:, 1])
    u = np.clip(np.einsum("ij,ij->i", p - track[:-1], seg) / np.maximum(lengths ** 2, 1e-12),
                0.0, 1.0)
    nearest = int(np.argmin(np.hypot(*(track[:-1] + u[:, None] * seg - p).T)))
    s = u[nearest] * lengths[nearest] + distance
    for i in range(nearest, len(seg)):
        if s <= lengths[i]:
            return track[i] + seg[i] * (s / max(lengths[i], 1e-12))
        s -= lengths[i]
    return track[-1]


def _points_ahead(track: np.ndarray, p: np.ndarray, distance: float, step: float = 0.2):
    return [lookahead_point(track, p, d) for d in np.arange(0.0, distance + 1e-9, step)]


def _into_grid(grid: TraversabilityGrid, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """The last point inside the grid on the straight line from start to goal."""
    for u in np.linspace(1.0, 0.0, 41):
        q = start + u * (goal - start)
        if grid.contains(q):
            return q
    return start
