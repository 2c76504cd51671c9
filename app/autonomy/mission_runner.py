"""The mission runner: the closed loop of DESIGN.md, one 10 Hz tick at a time.

Every tick: five LLC steps of 20 ms (each: IMU + encoders -> odometry; the LLC's observation with
its wheel scan from the elevation map; 8 physics steps at 400 Hz while the LiDARs sweep) ->
the top LiDAR's sweep to the localizer (odometry as the prior) -> the dome sweeps into the
elevation map and the camera's people detections into the buffer, both placed with the
estimate -> anchor pursuit on the route (WP1, WP2, progress) -> the navigator's velocity
command -> supervision (goals, blocked ways, localization, falls) -> publishers.
Navigation uses the estimate only; ground truth is read for the telemetry's `true_*` columns,
the fall check and the people clearance (scoring).
"""

import logging
import math
import threading
import time
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Protocol

import mujoco
import numpy as np

from app.autonomy.anchor_pursuit import AnchorPursuit, RouteProgress, Waypoints
from app.autonomy.elevation_map import ElevationMap
from app.autonomy.graph import NavGraph
from app.autonomy.localization import (
    Estimate,
    Localizer,
    PrescanMap,
    Status,
    pose_from_xyz_rpy,
    yaw_of,
)
from app.autonomy.mission_statistics import summary_figures
from app.autonomy.navigator import Navigator, NavigatorInput, NavigatorOutput
from app.autonomy.odometry import Odometry
from app.autonomy.people_buffer import PeopleBuffer
from app.autonomy.perception import LocalizationFailed, Perception
from app.autonomy.robot_io import Onboard
from app.autonomy.routing import NoRoute, Router
from app.autonomy.telemetry import STATUS_CODES, Telemetry
from policies.llc.policy import LLCPolicy
from sim.pedestrians import detect_people
from sim.robot import constants as rc
from sim.sensors import (
    FRONT_DOME,
    REAR_DOME,
    VLP16,
    base_contact,
    ground_truth_twist,
    wheel_contacts,
)
from sim.site import Site
from sim.world import Roadblock, World, ground_height

log = logging.getLogger("citynav.mission")
TICK_S = rc.HLC_DT
LLC_STEPS_PER_TICK = round(TICK_S / rc.LLC_DT)  # 5
FOOTPRINT_HALF = (0.45, 0.35)  # m: the robot's footprint (wheels included), for clearance


@dataclass(frozen=True)
class MissionGoal:
    node: int
    name: str | None = None

    @property
    def label(self) -> str:
        return self.name or f"node {self.node}"


@dataclass(frozen=True)
class RunnerConfig:
    realtime: bool = False
    """pace the loop to the wall clock (the live view); else as fast as the machine allows."""
    seed: int = 0
    with_people: bool = True
    parallel_lidars: bool = True
    """cast the dome LiDARs on a second thread beside the top one."""
    goal_radius: float = 0.5
    """m: the mission's last goal is reached this close."""
    stop_radius: float = 1.0
    """m: an intermediate goal is reached this close (the robot drives on)."""
    blocked_s: float = 2.0
    """s the navigator may find no safe way to WP1 before the edge counts as blocked."""
    stall_s: float = 20.0
    stall_progress_m: float = 0.5
    """no progress of this much along the route in `stall_s` counts as blocked too."""
    lost_timeout_s: float = 30.0
    """s of LOST localization (standing, relocalizing) before the mission fails."""
    roadblocks: tuple[Roadblock, ...] = ()
    """boxes the simulation holds ready to put in the robot's way (tests, scenarios)."""
    min_speed_budget: float = 0.4
    """m/s: a leg that takes longer than its length at this speed (+ 60 s) fails."""


class Publisher(Protocol):
    """Where the loop's output goes: the store's recorder, the live view, nothing."""

    def tick(self, frame: "TickFrame") -> None: ...

    def event(self, event: "MissionEvent") -> None: ...

    def close(self, result: "MissionResult") -> None: ...


@dataclass(frozen=True)
class MissionEvent:
    t: float
    kind: str
    message: str
    data: dict = field(default_factory=dict)


@dataclass
class TickFrame:
    """Everything one tick produced (shared references: a publisher copies what it keeps)."""

    t: float
    row: np.ndarray
    estimate: np.ndarray
    world: World
    elevation: ElevationMap
    people: PeopleBuffer
    route: np.ndarray
    waypoints: Waypoints | None
    progress: RouteProgress | None
    output: NavigatorOutput
    navigator: str
    state: str
    scans: dict


@dataclass
class MissionResult:
    state: str
    reason: str
    goals_reached: int
    goals: int
    replans: int
    falls: int
    interventions: int
    navigator: str
    sim_s: float
    wall_s: float
    figures: dict
    profile_ms_per_tick: dict
    closed_edges: dict

    def summary(self) -> dict:
        return {"state": self.state, "reason": self.reason,
                "goals_reached": self.goals_reached, "goals": self.goals, **self.figures,
                "replans": self.replans, "interventions": self.interventions,
                "falls": self.falls, "navigator": self.navigator,
                "realtime_factor": round(self.sim_s / max(self.wall_s, 1e-9), 2),
                "sim_s": round(self.sim_s, 1), "wall_s": round(self.wall_s, 1),
                "closed_edges": {str(k): v for k, v in self.closed_edges.items()},
                "profile_ms_per_tick": self.profile_ms_per_tick}


class MissionControl:
    """Pause, resume and cancel, from another thread (the service's API)."""

    def __init__(self):
        self._pause, self._cancel = threading.Event(), threading.Event()

    def pause(self) -> None:
        self._pause.set()

    def resume(self) -> None:
        self._pause.clear()

    def cancel(self) -> None:
        self._cancel.set()

    @property
    def paused(self) -> bool:
        return self._pause.is_set()

    @property
    def cancelled(self) -> bool:
        return self._cancel.is_set()


class MissionFailed(Exception):
    pass


class MissionRunner:
    def __init__(self, site: Site, graph: NavGraph, goals: list[MissionGoal],
                 navigator: Navigator, prescan: PrescanMap, policy: LLCPolicy,
                 publishers: tuple[Publisher, ...] = (), config: RunnerConfig | None = None,
                 control: MissionControl | None = None, closed_edges: dict[int, str] | None = None,
                 localizer_factory=Localizer):
        if not goals:
            raise ValueError("a mission needs at least one goal")
        self.config = cfg = config or RunnerConfig()
        self.site, self.goals, self.navigator = site, list(goals), navigator
        self.prescan, self.publishers = prescan, publishers
        self.control = control or MissionControl()
        self.graph = graph
        self.router = Router(graph)  # this mission's own: closures stay with it
        self.closed = dict(closed_edges or {})
        for edge_id in self.closed:
            self.router.close_edge(edge_id)
        self.world = World(site, with_people=cfg.with_people, seed=cfg.seed,
                           parallel_lidars=cfg.parallel_lidars, roadblocks=cfg.roadblocks,
                           people_give_way=True)
        self.mounts = {s.name: sensor_mount(self.world.model, s.site)
                       for s in (VLP16, FRONT_DOME, REAR_DOME)}
        spawn = site.spawn  # where the operator put the robot: the initial guess
        self.guess = pose_from_xyz_rpy(spawn.x, spawn.y, rc.STANDING_BASE_HEIGHT, 0, 0, spawn.yaw)
        self.onboard = Onboard(self.world, policy, self.guess, cfg.seed)
        self.perception = Perception(prescan, self.mounts, localizer_factory)
        self.elevation, self.people = ElevationMap(), PeopleBuffer()
        self.pose = self.guess
        self.rng = np.random.default_rng(cfg.seed + 7)
        self.telemetry = Telemetry()
        self.profile: dict[str, float] = defaultdict(float)
        self.estimate: Estimate | None = None
        self.command = np.zeros(3)
        self.goal_index, self.replans, self.falls = 0, 0, 0
        self.tracker: AnchorPursuit | None = None
        self.lost_since: float | None = None
        self.degraded = False

    # --- the loop ---------------------------------------------------------------------------

    def run(self) -> MissionResult:
        start_wall, ticks = time.perf_counter(), 0
        state, reason = "succeeded", f"all {len(self.goals)} goals reached"
        self._event("start", f"mission of {len(self.goals)} goals with the "
                    f"{self.navigator.name} navigator")
        try:
            while self.goal_index < len(self.goals):
                if self.control.cancelled:
                    state, reason = "cancelled", "cancelled by the operator"
                    break
                self._tick()
                ticks += 1
                if self.config.realtime:
                    ahead = self.world.data.time - (time.perf_counter() - start_wall)
                    if ahead > 0:
                        time.sleep(ahead)
        except MissionFailed as failure:
            state, reason = "failed", str(failure)
        finally:
            self.perception.close()
            self.world.close()
        wall = time.perf_counter() - start_wall
        self._event("end", f"mission {state}: {reason}")
        result = MissionResult(
            state, reason, self.goal_index, len(self.goals), self.replans, self.falls,
            self.falls + int(state == "failed"), self.navigator.name, self.world.data.time, wall,
            summary_figures(self.telemetry.array(), self.world.index.mass),
            {k: round(v * 1e3 / max(ticks, 1), 3) for k, v in self.profile.items()},
            dict(self.closed))
        for publisher in self.publishers:
            publisher.close(result)
        return result

    def _tick(self) -> None:
        paused = self.control.paused
        command = np.zeros(3) if paused or self.tracker is None else self.command
        # 1. LLC at 50 Hz and physics at 400 Hz; the LiDARs sweep meanwhile (and perception
        #    works on the previous sweep in its thread)
        lidar_before, llc_before = self.world.lidar_seconds, self.onboard.llc_seconds
        tic, self.world.scans, contacts = time.perf_counter(), {}, np.zeros(4)
        for _ in range(LLC_STEPS_PER_TICK):
            self.onboard.step(command, self.pose, self.elevation)
            contacts += wheel_contacts(self.world.data, self.world.index)
        self.world.complete_sweeps()
        self.contact_ratio = contacts / LLC_STEPS_PER_TICK
        self._split_time(tic, lidar_before, llc_before)
        scans, t = dict(self.world.scans), self.world.data.time
        # 2. Localization and map of the previous sweep; the estimate carried to now by odometry
        self._perceive(scans, t)
        # 3. Route: anchor pursuit on the estimated position
        waypoints = progress = None
        if self.estimate is not None and self.tracker is None:
            self._plan_leg(self._nearest_node(), "first route")
        if self.tracker is not None:
            waypoints, progress = self.tracker.update(self._xy())
        # 4. Navigate: the navigator's command (none while paused or lost)
        output = NavigatorOutput(np.zeros(3))
        if waypoints is not None and not paused and not self._lost():
            tic = time.perf_counter()
            output = self.navigator.step(NavigatorInput(
                t, self.pose, waypoints, self.goal_index == len(self.goals) - 1,
                self.elevation, self.people, float(np.hypot(*self.onboard.velocity[:2])),
                self.onboard.policy.hidden_state()))
            self._time("navigator", tic)
        self.command = output.command
        # 5. Supervise: falls, localization, goals, blocked ways
        row = self._record(t, waypoints, progress, output)
        self._supervise(t, progress, output, paused)
        # 6. Publish
        frame = TickFrame(t, row, self.pose, self.world, self.elevation, self.people,
                          np.asarray(self.tracker.points if self.tracker else np.zeros((0, 2))),
                          waypoints, progress, output, self.navigator.name,
                          "paused" if paused else "running", scans)
        for publisher in self.publishers:
            publisher.tick(frame)

    # --- the steps ----------------------------------------------------------------------------

    def _perceive(self, scans: dict, t: float) -> None:
        """Collect the previous sweep's result, carry it to now, hand over this tick's sweep."""
        tic = time.perf_counter()
        done = self.perception.collect()
        self._time("perception_wait", tic)
        odometry_now = self.onboard.odometry.pose
        if done is not None:
            self.estimate, self.elevation, self.people = done.estimate, done.elevation, \
                done.people
            self.profile["localization"] += done.localization_ms / 1e3
            self.profile["elevation_map"] += done.mapping_ms / 1e3
            self.pose = done.estimate.pose @ np.linalg.inv(done.odometry_pose) @ odometry_now
        if VLP16.name not in scans:
            return
        increment = self.onboard.odometry.increment()
        if self.estimate is None:
            try:
                self.estimate = self.perception.initialize(scans[VLP16.name], self.guess)
            except LocalizationFailed as err:
                raise MissionFailed(str(err)) from None
            self.pose = self.estimate.pose
            self.onboard.odometry = Odometry(initial=self.pose)
            self._event("localized", f"localized at ({self.pose[0, 3]:.1f}, "
                        f"{self.pose[1, 3]:.1f}), fitness {self.estimate.health.fitness:.2f}")
            return
        seen = detect_people(self.world.model, self.world.data,
                             self.world.pedestrians.positions(t), self.rng)
        self.perception.submit(scans, increment, seen, t, odometry_now)

    def _supervise(self, t: float, progress: RouteProgress | None, output: NavigatorOutput,
                   paused: bool) -> None:
        if self._fallen():
            self.falls += 1
            raise MissionFailed(f"the robot fell at t = {t:.1f} s")
        if self.estimate is not None:
            self._watch_localization(t)
        if progress is None:
            return
        goal = self.goals[self.goal_index]
        if progress.finished:
            self._event("goal_reached", f"reached {goal.label}", {"goal": self.goal_index,
                                                                 "node": goal.node})
            self.goal_index += 1
            if self.goal_index < len(self.goals):
                self._plan_leg(goal.node, f"leg to {self.goals[self.goal_index].label}")
            return
        if paused or self._lost():
            self.stall_since, self.blocked_for = t, 0.0
            return
        # Blocked: no safe way to WP1 for a while, or no progress along the route
        self.blocked_for = self.blocked_for + TICK_S if output.blocked else 0.0
        if progress.distance_remaining_m < self.best_remaining - self.config.stall_progress_m:
            self.best_remaining, self.stall_since = progress.distance_remaining_m, t
        stalled = t - self.stall_since > self.config.stall_s
        if self.blocked_for >= self.config.blocked_s or stalled:
            self._close_and_replan(progress, "stalled" if stalled else "no safe way")
        if t - self.leg_start > self.leg_budget:
            raise MissionFailed(f"{goal.label} not reached in {self.leg_budget:.0f} s")

    def _watch_localization(self, t: float) -> None:
        status = self.estimate.status
        if status is Status.LOST:
            if self.lost_since is None:
                self.lost_since = t
                self._event("localization_lost", "localization LOST: stopping, relocalizing "
                            "against the prescan")
            elif t - self.lost_since > self.config.lost_timeout_s:
                raise MissionFailed(f"localization lost for {self.config.lost_timeout_s:.0f} s; "
                                    "relocalization found no fit")
            return
        if self.lost_since is not None:
            self._event("localization_recovered", f"relocalized after {t - self.lost_since:.1f}"
                        " s")
            self.lost_since = None
        degraded = status is Status.DEGENERATE
        if degraded and not self.degraded:
            self._event("localization_degenerate", "localization DEGENERATE: odometry carries "
                        "the weak direction", {"direction": self.estimate.health.direction
                                               .round(3).tolist()})
        self.degraded = degraded

    def _close_and_replan(self, progress: RouteProgress, why: str) -> None:
        route = self.tracker.route
        if progress.current_edge is None:  # blocked on the way to the route's first node
            start = self._nearest_node(exclude={route.nodes[0]})
            closed = []
        else:
            closed = self._close_both_ways(progress.current_edge, why)
            start = route.nodes[progress.next_index - 1]
        self.replans += 1
        self._event("replan", f"way blocked ({why}): closed edges {closed}, re-planning from "
                    f"node {start}", {"closed": closed, "from": start})
        self._plan_leg(start, "re-plan")

    def _close_both_ways(self, edge_id: int, why: str) -> list[int]:
        edge = next(e for e in self.graph.edges if e.id == edge_id)
        twins = [e.id for e in self.graph.edges if e.start == edge.end and e.end == edge.start]
        for eid in (edge_id, *twins):
            self.router.close_edge(eid)
            self.closed[eid] = f"blocked ({why}) at t = {self.world.data.time:.1f} s"
        return [edge_id, *twins]

    def _plan_leg(self, start: int, why: str) -> None:
        goal = self.goals[self.goal_index]
        try:
            route = self.router.shortest_path(start, goal.node)
        except NoRoute:
            raise MissionFailed(f"{goal.label} is unreachable: no route from node {start} with "
                                f"edges {sorted(self.closed)} closed") from None
        last = self.goal_index == len(self.goals) - 1
        radius = self.config.goal_radius if last else self.config.stop_radius
        self.tracker = AnchorPursuit(route, goal_radius=radius, start=self._xy())
        self.navigator.reset()
        t = self.world.data.time
        self.leg_start, self.stall_since, self.blocked_for = t, t, 0.0
        self.best_remaining = math.inf
        self.leg_budget = 60.0 + (route.length_m + 5.0) / self.config.min_speed_budget
        self._event("route", f"{why}: {len(route.nodes)} nodes, {route.length_m:.0f} m to "
                    f"{goal.label}", {"nodes": list(route.nodes), "length_m": route.length_m})

    # --- helpers ----------------------------------------------------------------------------

    def _lost(self) -> bool:
        return self.estimate is not None and self.estimate.status is Status.LOST

    def _xy(self) -> tuple[float, float]:
        return float(self.pose[0, 3]), float(self.pose[1, 3])

    def _nearest_node(self, exclude: set[int] = frozenset()) -> int:
        x, y = self._xy()
        xy, ids = self.router.xy, self.router.ids
        d = np.hypot(xy[:, 0] - x, xy[:, 1] - y)
        d[np.isin(ids, list(exclude))] = np.inf
        return int(ids[int(np.argmin(d))])

    def _fallen(self) -> bool:
        d, idx = self.world.data, self.world.index
        a = idx.base_qpos_adr
        up = 1 - 2 * (d.qpos[a + 4] ** 2 + d.qpos[a + 5] ** 2)  # R[2, 2] of the base
        low = d.qpos[a + 2] - ground_height(self.world.model, d, d.qpos[a], d.qpos[a + 1],
                                            d.qpos[a + 2]) < 0.2
        return bool(base_contact(d, idx) or up < 0.3 or low)

    def _record(self, t: float, waypoints: Waypoints | None, progress: RouteProgress | None,
                output: NavigatorOutput) -> np.ndarray:
        w, idx = self.world, self.world.index
        d, a = w.data, idx.base_qpos_adr
        v, omega = ground_truth_twist(d, idx)
        qd = d.qvel[idx.dof_adr]
        tau = w.torques
        est = self.estimate
        row = {"t": t, "true_x": d.qpos[a], "true_y": d.qpos[a + 1], "true_z": d.qpos[a + 2],
               "true_yaw": _quat_yaw(d.qpos[a + 3:a + 7]), "cmd_vx": output.command[0],
               "cmd_vy": output.command[1], "cmd_wz": output.command[2], "true_vx": v[0],
               "true_vy": v[1], "true_wz": omega[2], "power_w": self.onboard.take_mean_power(),
               "leg_tau_sq": float(np.sum(tau[:12] ** 2)),
               "contact": self.contact_ratio, "q": d.qpos[idx.qpos_adr], "qd": qd,
               "tau": tau, "goal_index": self.goal_index, "blocked": float(output.blocked),
               "person_clearance_m": self._person_clearance(t), "fallen": 0.0}
        if est is not None:
            row.update(est_x=self.pose[0, 3], est_y=self.pose[1, 3], est_z=self.pose[2, 3],
                       est_yaw=yaw_of(self.pose), loc_status=STATUS_CODES[est.status.value],
                       loc_std_m=est.position_std, loc_fitness=est.health.fitness)
        if waypoints is not None:
            row.update(wp1_x=waypoints.wp1[0], wp1_y=waypoints.wp1[1], wp2_x=waypoints.wp2[0],
                       wp2_y=waypoints.wp2[1], next_node=progress.next_node,
                       remaining_m=progress.distance_remaining_m, eta_s=progress.eta_s)
        return self.telemetry.append(row)

    def _person_clearance(self, t: float) -> float:
        """m from the nearest person's centre to the robot's footprint (ground truth)."""
        people = self.world.pedestrians.positions(t)
        if not len(people):
            return math.nan
        d, a = self.world.data, self.world.index.base_qpos_adr
        yaw = _quat_yaw(d.qpos[a + 3:a + 7])
        rel = np.asarray(people)[:, :2] - d.qpos[a:a + 2]
        c, s = math.cos(yaw), math.sin(yaw)
        local = np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]], 1)
        outside = np.maximum(np.abs(local) - FOOTPRINT_HALF, 0.0)
        return float(np.min(np.hypot(outside[:, 0], outside[:, 1])))

    def _event(self, kind: str, message: str, data: dict | None = None) -> None:
        event = MissionEvent(float(self.world.data.time), kind, message, data or {})
        log.info("t=%6.1f %s: %s", event.t, kind, message)
        for publisher in self.publishers:
            publisher.event(event)

    def _time(self, stage: str, tic: float) -> None:
        self.profile[stage] += time.perf_counter() - tic

    def _split_time(self, tic: float, lidar_before: float, llc_before: float) -> None:
        """The LLC steps' time split into ray casting, LLC (observation + inference), physics."""
        lidar = self.world.lidar_seconds - lidar_before
        llc = self.onboard.llc_seconds - llc_before
        self.profile["lidar"] += lidar
        self.profile["llc"] += llc
        self.profile["physics"] += time.perf_counter() - tic - lidar - llc


def sensor_mount(model: mujoco.MjModel, site_name: str) -> np.ndarray:
    """Mounting pose of a sensor site in the base frame (the sites hang off the base)."""
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.site(site_name).quat)
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = rot.reshape(3, 3), model.site(site_name).pos
    return out


def _quat_yaw(q: np.ndarray) -> float:
    w, x, y, z = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
