"""The live layers of the 3D view: what a running mission looks like, drawn from `LiveSample`s.

Built once; every layer keeps its handle and is updated by assignment, one `server.atomic()`
batch per sample (a point cloud's points and colours arrive together). Scene paths:
/robot/<body> and /people/<body> (the scene's, placed from ground truth), /live/estimate (the
estimated base pose as axes), /live/elevation (the elevation map as height-coloured squares,
every 4th cell: 0.2 m), /live/people_buffer (a disc per tracked person, its radius the
buffer's), /live/lidar (the sweeps placed with the estimate; off unless the panel's toggle is
on), /live/route (the leg the robot follows), /live/wp1, /live/wp2, /live/command (the velocity
command as an arrow: one second of travel), /live/path (the navigator's local path).
The "Live" panel shows the mission, the navigator, the progress and the command, and plots the
speed and COT over the last minute (uPlot, drawn by viser's own client).
"""

import math
import time

import numpy as np
import viser
import viser.transforms as vtf
import viser.uplot as uplot

from app.autonomy.telemetry import INDEX
from frontend.live import History, LiveSample
from frontend.scene import EDGE_LIFT, LINE_PX, DashboardScene
from sim.robot.constants import STANDING_BASE_HEIGHT

ELEVATION_STRIDE = 4  # cells: 0.05 m -> 0.2 m squares, 40 x 40 at most
LIDAR_POINTS = 6000  # drawn at most, over all sensors
HEIGHT_RANGE = (-0.5, 1.0)  # m around the ground under the robot: the colour map's ends
PLOT_S = 0.5  # s: the plots at 2 Hz beside the scene's 10 Hz
LIVE_COLOURS = {"route": (0, 200, 230), "wp1": (255, 215, 0), "wp2": (255, 140, 0),
                "command": (230, 30, 200), "path": (255, 255, 255), "people": (255, 90, 40),
                "lidar": (240, 240, 250)}
# a perceptual ramp (low: blue, high: yellow) for the elevation map
RAMP = np.array([[48, 18, 59], [70, 107, 227], [40, 188, 235], [50, 241, 151],
                 [164, 252, 60], [238, 207, 58], [251, 128, 34], [212, 52, 6]], dtype=float)


def height_colours(z: np.ndarray, ground: float) -> np.ndarray:
    """uint8 (n, 3) colours of heights, relative to the ground under the robot."""
    lo, hi = HEIGHT_RANGE
    u = np.clip((np.asarray(z) - ground - lo) / (hi - lo), 0.0, 1.0) * (len(RAMP) - 1)
    k = np.minimum(u.astype(int), len(RAMP) - 2)
    f = (u - k)[:, None]
    return (RAMP[k] * (1 - f) + RAMP[k + 1] * f).astype(np.uint8)


def elevation_points(sample: LiveSample) -> np.ndarray:
    """(n, 3) map-frame centres of the known cells, every ELEVATION_STRIDE-th cell."""
    em = sample.elevation
    s, res = ELEVATION_STRIDE, em.config.resolution
    height = em.height[s // 2::s, s // 2::s]
    i, j = np.nonzero(np.isfinite(height))
    # cell (i, j) of the grid: x along the first index, y along the second
    x = em.origin[0] + (i * s + s // 2 + 0.5) * res
    y = em.origin[1] + (j * s + s // 2 + 0.5) * res
    return np.c_[x, y, height[i, j]]


def lidar_points(sample: LiveSample) -> np.ndarray:
    """The sweeps in the map frame (placed with the estimate), thinned to LIDAR_POINTS."""
    clouds = [(scan.points, sample.estimate @ sample.mounts[name])
              for name, scan in sample.scans.items() if name in sample.mounts]
    total = sum(len(points) for points, _ in clouds)
    if not total:
        return np.zeros((0, 3))
    stride = max(1, math.ceil(total / LIDAR_POINTS))
    return np.concatenate([points[::stride] @ pose[:3, :3].T + pose[:3, 3]
                           for points, pose in clouds])


def yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def rotation_quat(rot: np.ndarray) -> np.ndarray:
    """wxyz of a rotation matrix."""
    return vtf.SO3.from_matrix(rot).wxyz


class LiveScene:
    """The live layers and the "Live" panel; `draw` puts one sample on them."""

    def __init__(self, server: viser.ViserServer, scene: DashboardScene):
        self.server, self.scene = server, scene
        add = server.scene
        self.frames = list(scene.bodies.values())
        self.estimate = add.add_frame("/live/estimate", axes_length=0.8, axes_radius=0.04,
                                      visible=False)
        add.add_label("/live/estimate/label", "estimate", position=(0.0, 0.0, 0.9),
                      anchor="bottom-center")
        empty = np.zeros((1, 3), dtype=np.float32)
        self.elevation = add.add_point_cloud(
            "/live/elevation", empty, (0, 0, 0), point_size=ELEVATION_STRIDE * 0.05,
            point_shape="square", point_shading="flat", precision="float32", visible=False)
        self.people = add.add_point_cloud(
            "/live/people_buffer", empty, LIVE_COLOURS["people"], point_size=1.0,
            point_shape="circle", point_shading="flat", precision="float32", visible=False)
        self.lidar = add.add_point_cloud(
            "/live/lidar", empty, LIVE_COLOURS["lidar"], point_size=0.06,
            point_shape="circle", precision="float32", visible=False)
        self.wp = [add.add_icosphere(f"/live/{name}", radius=0.3 if name == "wp1" else 0.22,
                                     color=LIVE_COLOURS[name], visible=False)
                   for name in ("wp1", "wp2")]
        self.command = add.add_arrows(
            "/live/command", np.zeros((1, 2, 3)), LIVE_COLOURS["command"], shaft_radius=0.05,
            head_radius=0.14, head_length=0.3, visible=False)
        self.route = add.add_line_segments(
            "/live/route", np.zeros((1, 2, 3)), LIVE_COLOURS["route"],
            thickness=1.6 * LINE_PX, thickness_units="screen", visible=False)
        self.path = add.add_line_segments(
            "/live/path", np.zeros((1, 2, 3)), LIVE_COLOURS["path"], thickness=LINE_PX,
            thickness_units="screen", visible=False)
        self._route_key: bytes | None = None
        self._plotted = -math.inf
        self._build_panel(server.gui)

    def _build_panel(self, gui) -> None:
        self.folder = gui.add_folder("Live")
        with self.folder:
            self.status = gui.add_markdown("No mission running.")
            self.progress = gui.add_markdown("")
            self.show_lidar = gui.add_checkbox(
                "LiDAR points", False, hint="Draw the sweeps (placed with the estimate).")
            empty = (np.zeros(1), np.zeros(1), np.zeros(1))
            axes = (uplot.Axis(label="s"), uplot.Axis())
            self.speed_plot = gui.add_uplot(
                empty, (uplot.Series(label="t"),
                        uplot.Series(label="speed m/s", stroke="#1f77b4", width=2),
                        uplot.Series(label="command m/s", stroke="#e377c2", width=1.5)),
                title="Speed (last minute)", axes=axes, height=170,
                scales={"x": uplot.Scale(time=False), "y": uplot.Scale(range=(0.0, None))})
            self.cot_plot = gui.add_uplot(
                empty[:2], (uplot.Series(label="t"),
                            uplot.Series(label="COT", stroke="#2ca02c", width=2)),
                title="COT_mech (held below 0.2 m/s)", axes=axes, height=150,
                scales={"x": uplot.Scale(time=False), "y": uplot.Scale(range=(0.0, None))})
        self.show_lidar.on_update(lambda _: None if self.show_lidar.value else
                                  setattr(self.lidar, "visible", False))

    # --- drawing ---------------------------------------------------------------------------------

    def draw(self, sample: LiveSample, history: History, mission: str) -> None:
        """One sample on every layer; `mission` heads the panel ("Mission 3")."""
        est = sample.estimate
        ground = float(est[2, 3]) - STANDING_BASE_HEIGHT
        with self.server.atomic():
            self._bodies(sample)
            self.estimate.position = est[:3, 3]
            self.estimate.wxyz = rotation_quat(est[:3, :3])
            self.estimate.visible = True
            self._elevation(sample, ground)
            self._people(sample, ground)
            self._lidar(sample)
            self._route(sample)
            self._waypoints(sample, ground)
            self._command(sample)
            self._path(sample, ground)
        self._panel(sample, mission)
        now = time.monotonic()
        if len(history.t) >= 2 and now - self._plotted >= PLOT_S:
            self._plotted = now
            self._plots(history)

    def ended(self, mission: str, state: str, reason: str) -> None:
        """The mission is over: the moving layers go, the robot stays where it stopped."""
        with self.server.atomic():
            for handle in (self.command, self.path, self.lidar, *self.wp, self.route):
                handle.visible = False
        self._route_key = None
        self.status.content = f"**{mission}** {state}: {reason}"
        self.progress.content = ""

    def _bodies(self, sample: LiveSample) -> None:
        for frame, pos, quat in zip(self.frames, sample.body_pos, sample.body_quat,
                                    strict=True):
            if np.isfinite(pos[0]):
                frame.position = pos
                frame.wxyz = quat

    def _elevation(self, sample: LiveSample, ground: float) -> None:
        points = elevation_points(sample)
        if not len(points):
            self.elevation.visible = False
            return
        self.elevation.points = points.astype(np.float32)
        self.elevation.colors = height_colours(points[:, 2], ground)
        self.elevation.visible = True

    def _people(self, sample: LiveSample, ground: float) -> None:
        buffer = sample.people
        tracks = [t for t in buffer.tracks if buffer.weight(t, sample.t) > 0]
        if not tracks:
            self.people.visible = False
            return
        self.people.points = np.array([(*t.xy[:2], ground + 0.05) for t in tracks],
                                      dtype=np.float32)
        self.people.point_size = 2 * buffer.config.radius
        self.people.visible = True

    def _lidar(self, sample: LiveSample) -> None:
        if not self.show_lidar.value:
            return
        points = lidar_points(sample)
        if not len(points):
            return  # the sweeps come every tick; a tick without them keeps the last drawn
        self.lidar.points = points.astype(np.float32)
        self.lidar.visible = True

    def _route(self, sample: LiveSample) -> None:
        route = sample.route
        key = route.tobytes()
        if key == self._route_key:
            return
        self._route_key = key
        if len(route) < 2:
            self.route.visible = False
            return
        xyz = np.array([(x, y, self.scene.ground_z(x, y) + EDGE_LIFT + 0.3) for x, y in route])
        self._set_segments(self.route, xyz)

    def _waypoints(self, sample: LiveSample, ground: float) -> None:
        wps = sample.waypoints
        for handle, xy in zip(self.wp, (wps.wp1, wps.wp2) if wps else (None, None),
                              strict=True):
            if xy is None:
                handle.visible = False
            else:
                handle.position = (xy[0], xy[1], ground + 0.35)
                handle.visible = True

    def _command(self, sample: LiveSample) -> None:
        vx, vy, _ = sample.command
        if math.hypot(vx, vy) < 0.02:
            self.command.visible = False
            return
        est = sample.estimate
        start = est[:3, 3] + [0.0, 0.0, 0.35]
        end = start + est[:3, :2] @ np.array([vx, vy])  # one second of travel
        self.command.points = np.array([[start, end]], dtype=np.float32)
        self.command.visible = True

    def _path(self, sample: LiveSample, ground: float) -> None:
        path = sample.path.reshape(-1, 2)
        if len(path) < 2:
            self.path.visible = False
            return
        self._set_segments(self.path, np.c_[path, np.full(len(path), ground + 0.15)])

    @staticmethod
    def _set_segments(handle: viser.LineSegmentsHandle, xyz: np.ndarray) -> None:
        """A polyline on a line-segments layer (of one colour)."""
        handle.points = np.stack([xyz[:-1], xyz[1:]], axis=1).astype(np.float32)
        handle.visible = True

    def _panel(self, sample: LiveSample, mission: str) -> None:
        row = sample.row
        self.status.content = (
            f"**{mission}** {sample.state}, t = {sample.t:.1f} s  \n"
            f"Navigator: **{sample.navigator}**  \n"
            f"Command: v_x {sample.command[0]:+.2f}, v_y {sample.command[1]:+.2f} m/s, "
            f"omega_z {sample.command[2]:+.2f} rad/s  \n"
            f"Speed {math.hypot(row[INDEX['true_vx']], row[INDEX['true_vy']]):.2f} m/s, "
            f"localization {_status(row[INDEX['loc_status']])}")
        p = sample.progress
        if p is None:
            self.progress.content = "Localizing, planning the route..."
            return
        edge = f"edge {p.current_edge}" if p.current_edge is not None else "to the route"
        goal = int(row[INDEX["goal_index"]]) + 1
        self.progress.content = (
            f"Goal {goal}: {edge}, next node {p.next_node}  \n"
            f"**{p.distance_remaining_m:.1f} m** remaining, ETA {_eta(p.eta_s)}")

    def _plots(self, history: History) -> None:
        t = history.t - history.t[-1]  # seconds before now
        self.speed_plot.data = (t, history.speed, history.command)
        cot = hold_last(history.cot)  # uPlot draws no NaN: from the first moving tick on
        moving = np.isfinite(cot)
        if moving.any():
            first = int(np.argmax(moving))
            self.cot_plot.data = (t[first:], cot[first:])


def hold_last(values: np.ndarray) -> np.ndarray:
    """Each NaN replaced by the last finite value before it (NaN while there is none)."""
    last = np.maximum.accumulate(np.where(np.isfinite(values), np.arange(len(values)), -1))
    return np.where(last >= 0, values[np.maximum(last, 0)], np.nan)


def _status(code: float) -> str:
    return {0: "OK", 1: "DEGENERATE", 2: "LOST"}.get(int(code), "starting") \
        if np.isfinite(code) else "starting"


def _eta(seconds: float) -> str:
    minutes, secs = divmod(int(math.ceil(seconds)), 60)
    return f"{minutes} min {secs:02d} s" if minutes else f"{secs} s"
