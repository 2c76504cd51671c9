"""`citynav bench localization`: the onboard perception along a scripted route of a site.

The robot plays back a ground-truth trajectory (kinematic: its base pose is set every physics
step, 400 Hz, and `mj_kinematics` run) along the default site's sidewalks and crossings, past
the pedestrians and through the 30 m arcade. The simulated LiDARs of `sim.sensors` sweep
during that motion (so scans carry real motion distortion), the people detector runs at
10 Hz, and odometry integrates a noisy gyro (`sim.sensors.ImuNoise`, plus a turn-on bias) and
a noisy base velocity (scale error and white noise; kinematic playback has no wheel slip).
Every top-LiDAR sweep goes to the localizer (prescan + odometry prior); the dome sweeps,
placed with the *estimated* pose, go to the elevation map. Figures compare the estimate with
the ground truth, against odometry alone and plain KISS-ICP odometry (no prescan).
"""

import logging
import time
from collections import defaultdict
from dataclasses import dataclass

import mujoco
import numpy as np
from kiss_icp.config import load_config
from kiss_icp.kiss_icp import KissICP
from scipy.spatial.transform import Rotation

from app.autonomy.elevation_map import ElevationMap
from app.autonomy.localization import Localizer, LocalizerConfig, PrescanMap, Status, yaw_of
from app.autonomy.odometry import Odometry, se3
from app.autonomy.people_buffer import PeopleBuffer, base_to_map
from app.autonomy.pointcloud_io import read_point_cloud
from sim.pedestrians import Pedestrians, detect_people
from sim.prescan import ensure_prescan
from sim.robot import constants as rc
from sim.sensors import FRONT_DOME, REAR_DOME, VLP16, ImuNoise, RobotIndex, RotatingLidar
from sim.site import Site, load_site
from sim.world import build_model, standing_qpos

log = logging.getLogger(__name__)

# Via points on the default site's walkable network: from the spawn along the plaza, across
# the street, through the arcade, back along the terrace block and across again (~233 m).
ROUTE = ((-15.0, 0.0), (-7.0, 0.0), (-7.0, -20.0), (-7.0, -34.0), (7.0, -34.0),
         (7.0, -53.5), (48.0, -53.5), (48.0, -34.0), (48.0, -20.0), (7.0, -20.0),
         (-7.0, -20.0), (-7.0, 0.0), (-15.0, 0.0))
QUICK_ROUTE = ((7.0, -34.0), (7.0, -53.5), (48.0, -53.5))  # into and through the arcade
CORRIDOR_GEOM = "arcade_roof"  # the covered passage: its roof's footprint


@dataclass(frozen=True)
class BenchConfig:
    speed: float = 1.5
    """m/s along the route."""
    lookahead: float = 1.0
    """m: pure-pursuit look-ahead of the scripted motion."""
    max_turn_rate: float = 1.2
    odometry_every: int = 2
    """physics steps per odometry sample (200 Hz)."""
    gyro_turn_on_bias: float = 0.002
    """rad/s (1 sigma) per axis, on top of ImuNoise's random walk."""
    velocity_scale_error: float = 0.03
    velocity_noise: float = 0.05
    """m/s, white, per axis."""
    elevation_eval_every: int = 50
    """scans between two elevation-map evaluations against the true terrain."""
    open_margin: float = 5.0
    edge_margin_cells: int = 2
    """elevation RMSE leaves out cells this close (in cells) to a step of more than 5 cm: the
    range noise (2 cm) spreads a wall's returns 5-10 cm into the cells beside it."""
    """m: scans this far outside the corridor's footprint count as open streets."""
    seed: int = 0


@dataclass
class Trajectory:
    t: np.ndarray
    position: np.ndarray  # (n, 3) base
    rotation: np.ndarray  # (n, 3, 3)

    def pose(self, k: int) -> np.ndarray:
        return se3(self.rotation[k], self.position[k])


def scripted_trajectory(model: mujoco.MjModel, data: mujoco.MjData, route, cfg: BenchConfig,
                        dt: float = rc.PHYSICS_DT) -> Trajectory:
    """Pure pursuit along the route's polyline at constant speed; z and pitch follow the
    ground under the wheels (low-passed, as the legs would absorb a curb)."""
    points = np.array(route, dtype=float)
    seg = np.diff(points, axis=0)
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(seg, axis=1))])
    x, y = points[0]
    yaw = np.arctan2(*seg[0][::-1])
    xs, ys, yaws = [], [], []
    s_done = 0.0
    while True:
        xs.append(x), ys.append(y), yaws.append(yaw)
        # Project onto the path (locally), then aim at the look-ahead point
        s_done = _progress(points, cum, np.array([x, y]), s_done)
        if s_done >= cum[-1] - 0.05:
            break
        target = _at(points, cum, min(s_done + cfg.lookahead, cum[-1]))
        alpha = np.arctan2(target[1] - y, target[0] - x) - yaw
        alpha = (alpha + np.pi) % (2 * np.pi) - np.pi
        omega = np.clip(2 * cfg.speed * np.sin(alpha) / cfg.lookahead, -cfg.max_turn_rate,
                        cfg.max_turn_rate)
        x, y = x + cfg.speed * np.cos(yaw) * dt, y + cfg.speed * np.sin(yaw) * dt
        yaw += omega * dt
    xs, ys, yaws = np.array(xs), np.array(ys), np.array(yaws)
    # Ground under the front and hind wheels -> base height and pitch
    heading = np.stack([np.cos(yaws), np.sin(yaws)], axis=1)
    front = _ground(model, data, np.stack([xs, ys], 1) + 0.3 * heading)
    hind = _ground(model, data, np.stack([xs, ys], 1) - 0.3 * heading, start=front[0])
    alpha = dt / 0.15
    z, pitch = np.empty(len(xs)), np.empty(len(xs))
    zf, ph = (front[0] + hind[0]) / 2, 0.0
    for k in range(len(xs)):
        zf += alpha * ((front[k] + hind[k]) / 2 - zf)
        ph += alpha * (-np.arctan2(front[k] - hind[k], 0.6) - ph)
        z[k], pitch[k] = zf, ph
    rotation = Rotation.from_euler("ZY", np.stack([yaws, pitch], 1)).as_matrix()
    position = np.stack([xs, ys, z + rc.STANDING_BASE_HEIGHT], axis=1)
    return Trajectory(np.arange(len(xs)) * dt, position, rotation)


def _progress(points, cum, p, s_min):
    best, best_d = s_min, np.inf
    for i in range(len(points) - 1):
        a, b = points[i], points[i + 1]
        length = cum[i + 1] - cum[i]
        u = np.clip(np.dot(p - a, b - a) / length ** 2, 0.0, 1.0)
        s = cum[i] + u * length
        d = np.linalg.norm(a + u * (b - a) - p)
        if s_min - 0.5 <= s <= s_min + 3.0 and d < best_d:
            best, best_d = s, d
    return max(best, s_min)


def _at(points, cum, s):
    i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(points) - 2)
    u = (s - cum[i]) / (cum[i + 1] - cum[i])
    return points[i] + u * (points[i + 1] - points[i])


_WORLD = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)


def _ground(model, data, xy: np.ndarray, start: float | None = None,
            clearance: float = 1.0) -> np.ndarray:
    """Ground heights along a path, each cast from `clearance` above the previous one (so
    that the path passes under roofs); the first from high above unless `start` is given."""
    out = np.empty(len(xy))
    geom = np.zeros(1, np.int32)
    last = start
    for i, (x, y) in enumerate(xy):
        top = 50.0 if last is None else last + clearance
        d = mujoco.mj_ray(model, data, np.array([x, y, top]), np.array([0.0, 0.0, -1.0]),
                          _WORLD, 1, -1, geom)
        out[i] = last = top - d if d >= 0 else 0.0
    return out


def true_terrain(model, data, xy: np.ndarray, ceiling: float) -> np.ndarray:
    """Height of the static twin at each (x, y) seen from `ceiling` down; NaN inside an
    obstacle that rises above the ceiling (a building: the map keeps only its lower part)."""
    out = np.full(len(xy), np.nan)
    g_top, g_low = np.zeros(1, np.int32), np.zeros(1, np.int32)
    down = np.array([0.0, 0.0, -1.0])
    for i, (x, y) in enumerate(xy):
        d_top = mujoco.mj_ray(model, data, np.array([x, y, 60.0]), down, _WORLD, 1, -1, g_top)
        if d_top >= 0 and 60.0 - d_top > ceiling and _inside(model, data, g_top[0],
                                                              np.array([x, y, ceiling])):
            continue  # the ceiling is inside an obstacle (rays ignore the geom they start in)
        d_low = mujoco.mj_ray(model, data, np.array([x, y, ceiling]), down, _WORLD, 1, -1,
                              g_low)
        if d_low >= 0:
            out[i] = ceiling - d_low
    return out


def _inside(model, data, geom: int, point: np.ndarray) -> bool:
    """Is a point inside a box, cylinder or sphere geom."""
    local = data.geom_xmat[geom].reshape(3, 3).T @ (point - data.geom_xpos[geom])
    size, kind = model.geom_size[geom], model.geom_type[geom]
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        return bool(np.all(np.abs(local) <= size))
    if kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return bool(np.hypot(local[0], local[1]) <= size[0] and abs(local[2]) <= size[1])
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return bool(np.linalg.norm(local) <= size[0])
    return False


def _site_pose(model: mujoco.MjModel, name: str) -> np.ndarray:
    """Mounting pose of a sensor site in the base frame (the sites hang off the base)."""
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.site(name).quat)
    return se3(rot.reshape(3, 3), model.site(name).pos.copy())


def run_localization_bench(site_name: str, maps_dir, quick: bool = False,
                           config: BenchConfig | None = None, trace: dict | None = None) -> dict:
    """The figures of the docstring above; `trace`, when given, receives the per-scan rows."""
    cfg = config or BenchConfig()
    site = load_site(site_name, maps_dir)
    start_clock = time.perf_counter()
    model = build_model(site)
    data = mujoco.MjData(model)
    index = RobotIndex.from_model(model)
    mujoco.mj_forward(model, data)
    traj = scripted_trajectory(model, data, QUICK_ROUTE if quick else ROUTE, cfg)
    route_m = float(np.sum(np.linalg.norm(np.diff(traj.position[:, :2], axis=0), axis=1)))
    log.info("route %.0f m, %.0f s; loading the prescan", route_m, traj.t[-1])
    prescan = PrescanMap.from_points(read_point_cloud(ensure_prescan(site)))
    load_s = time.perf_counter() - start_clock
    return _run(site, model, data, index, traj, prescan, cfg, route_m, load_s, trace)


def _run(site: Site, model, data, index, traj: Trajectory, prescan: PrescanMap,
         cfg: BenchConfig, route_m: float, load_s: float, trace: dict | None) -> dict:
    rng = np.random.default_rng(cfg.seed)
    lidars = {s.name: RotatingLidar(s, model, cfg.seed + i)
              for i, s in enumerate((VLP16, FRONT_DOME, REAR_DOME))}
    mounts = {name: _site_pose(model, lidar.spec.site) for name, lidar in lidars.items()}
    people = Pedestrians(site.pedestrians)
    people.bind(model)
    top_mount = mounts[VLP16.name]
    localizer = Localizer(prescan, traj.pose(0), top_mount, LocalizerConfig())
    odometry, odometry_only = Odometry(), traj.pose(0)
    kiss, kiss_origin = _kiss_odometry(), None
    emap, buffer = ElevationMap(), PeopleBuffer()
    noise = _OdometryNoise(cfg, rng)
    qpos = standing_qpos(model, index, 0.0, 0.0, 0.0, 0.0)
    rec: dict[str, list] = defaultdict(list)
    a = index.base_qpos_adr
    for k in range(len(traj.t) - 1):
        t = traj.t[k]
        # Kinematic playback: the base where the script puts it, people where they walk
        qpos[a:a + 3] = traj.position[k]
        mujoco.mju_mat2Quat(qpos[a + 3:a + 7], traj.rotation[k].ravel())
        data.qpos[:], data.time = qpos, t
        people.update(model, data)
        mujoco.mj_kinematics(model, data)
        # The LiDARs fire the columns due by now, from the poses of now
        scans = {name: scan for name, lidar in lidars.items()
                 if (scan := lidar.update(model, data, t)) is not None}
        # Odometry from a noisy gyro and a noisy base velocity, up to now
        if k > 0 and k % cfg.odometry_every == 0:
            odometry.update(*noise.sample(traj.pose(k - cfg.odometry_every), traj.pose(k)))
        if VLP16.name not in scans:
            continue
        # Localize at the end of the top LiDAR's sweep; odometry alone and KISS-ICP beside it
        top, truth = scans[VLP16.name], traj.pose(k)
        increment = odometry.increment()
        estimate = localizer.update(top.points, top.timestamps, increment)
        odometry_only = odometry_only @ increment.delta
        tic = time.perf_counter()
        kiss.register_frame(top.points, top.timestamps)
        rec["kiss_ms"].append((time.perf_counter() - tic) * 1e3)
        kiss_origin = truth @ top_mount if kiss_origin is None else kiss_origin
        kiss_pose = kiss_origin @ kiss.last_pose @ np.linalg.inv(top_mount)
        # Elevation map from the dome sweeps, placed with the estimated pose
        elapsed = 0.0
        for name in (FRONT_DOME.name, REAR_DOME.name):
            if name in scans:
                mount = mounts[name]
                emap.update_scan(scans[name].points, scans[name].timestamps,
                                 estimate.pose @ mount,
                                 np.linalg.inv(mount) @ increment.delta @ mount,
                                 estimate.pose[:3, 3], t)
                elapsed += emap.update_ms
        # People: detections from the front camera, buffered in the map frame
        seen = detect_people(model, data, people.positions(t), rng)
        buffer.update(base_to_map(seen, estimate.pose)[:, :2], t)
        # Record the tick
        for key, value in (("truth", truth), ("estimate", estimate.pose),
                           ("odometry", odometry_only), ("kiss", kiss_pose),
                           ("ms", estimate.ms), ("status", estimate.status),
                           ("accepted", estimate.accepted), ("health", estimate.health),
                           ("std", estimate.position_std), ("elevation_ms", elapsed),
                           ("detections", len(seen))):
            rec[key].append(value)
        if len(rec["ms"]) % cfg.elevation_eval_every == 0:
            errors, every = _elevation_errors(model, data, emap, truth, people, t,
                                              cfg.edge_margin_cells)
            rec["elevation_errors"].append(errors)
            rec["elevation_all"].append(every)
        if len(rec["ms"]) % 100 == 0:
            log.info("%d scans, %.0f m of %.0f", len(rec["ms"]), t * cfg.speed, route_m)
    if trace is not None:
        trace.update(rec)
    return _figures(model, rec, cfg, route_m, load_s)


class _OdometryNoise:
    """Gyro and base-velocity samples of a motion step, with the bench's noise."""

    def __init__(self, cfg: BenchConfig, rng: np.random.Generator):
        self.cfg, self.rng, self.imu = cfg, rng, ImuNoise()
        self.gyro_bias = rng.normal(0.0, cfg.gyro_turn_on_bias, 3)

    def sample(self, before: np.ndarray, after: np.ndarray) -> tuple[np.ndarray, ...]:
        cfg, rng = self.cfg, self.rng
        dt = cfg.odometry_every * rc.PHYSICS_DT
        step = np.linalg.inv(before) @ after
        self.gyro_bias += rng.normal(0.0, self.imu.gyro_bias_walk * np.sqrt(dt), 3)
        gyro = Rotation.from_matrix(step[:3, :3]).as_rotvec() / dt + self.gyro_bias \
            + rng.normal(0.0, self.imu.gyro_std, 3)
        velocity = step[:3, 3] / dt * (1.0 + cfg.velocity_scale_error) \
            + rng.normal(0.0, cfg.velocity_noise, 3)
        return gyro, velocity, dt


def _elevation_errors(model, data, emap: ElevationMap, base: np.ndarray, people: Pedestrians,
                      t: float, margin: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Map minus true terrain on observed cells: away from edges and people; and all.

    "Away from people": more than 1 m from everyone now and from everyone at the time the cell
    was last measured (a cell measured with a person on it, then hidden behind them, still
    holds the person; that is the map's memory, not a terrain error)."""
    observed = np.isfinite(emap.height)
    centres = emap.cell_centers()
    ceiling = base[2, 3] + emap.config.max_height_above_base
    truth = np.full(emap.height.shape, np.nan)
    # The truth on observed cells and their neighbours (to find edges)
    near = _neighbourhood(np.pad(observed, margin), margin).any(axis=0)
    truth[near] = true_terrain(model, data, centres[near], ceiling)
    stack = _neighbourhood(np.pad(truth, margin, constant_values=np.nan), margin)
    with np.errstate(invalid="ignore"):
        flat = (np.nanmax(stack, axis=0) - np.nanmin(stack, axis=0) <= 0.05) & \
            np.isfinite(stack).all(axis=0)
    away = ~_near_people(centres, people.positions(t))
    for stamp in np.unique(emap.stamp[observed]):
        at = emap.stamp == stamp
        away[at] &= ~_near_people(centres[at], people.positions(stamp))
    every = observed & np.isfinite(truth) & away
    good = every & flat
    return emap.height[good] - truth[good], emap.height[every] - truth[every]


def _near_people(xy: np.ndarray, people_xy: np.ndarray) -> np.ndarray:
    """Which of the points (..., 2) lie within 1 m of a person."""
    near = np.zeros(xy.shape[:-1], dtype=bool)
    for px, py in people_xy:
        near |= np.hypot(xy[..., 0] - px, xy[..., 1] - py) <= 1.0
    return near


def _neighbourhood(padded: np.ndarray, radius: int = 1) -> np.ndarray:
    """((2r+1)^2, n, n): each cell's neighbourhood of radius r, from a layer padded by r."""
    w = 2 * radius + 1
    n0, n1 = padded.shape[0] - w + 1, padded.shape[1] - w + 1
    return np.stack([padded[i:i + n0, j:j + n1] for i in range(w) for j in range(w)])


def _kiss_odometry() -> KissICP:
    config = load_config(None)
    config.data.max_range = VLP16.max_range
    config.data.min_range = 0.6
    config.registration.max_num_threads = 1
    return KissICP(config)


def _corridor(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    geom = model.geom(CORRIDOR_GEOM)
    return geom.pos[:2] - geom.size[:2], geom.pos[:2] + geom.size[:2]


def _figures(model, rec: dict[str, list], cfg: BenchConfig, route_m: float,
             load_s: float) -> dict:
    truth, estimate = np.array(rec["truth"]), np.array(rec["estimate"])
    errors = np.linalg.norm(estimate[:, :3, 3] - truth[:, :3, 3], axis=1)
    yaw = np.array([yaw_of(e) - yaw_of(t) for e, t in zip(estimate, truth, strict=True)])
    yaw_err = np.degrees(np.abs((yaw + np.pi) % (2 * np.pi) - np.pi))

    def ate(poses):
        return round(float(np.linalg.norm(np.array(poses)[:, :3, 3] - truth[:, :3, 3],
                                          axis=1).mean()), 4)

    status = np.array([s.value for s in rec["status"]])
    degenerate = status == Status.DEGENERATE.value
    lo, hi = _corridor(model)
    xy = truth[:, :2, 3]
    inside = np.all((xy >= lo) & (xy <= hi), axis=1)
    outside = np.any((xy < lo - cfg.open_margin) | (xy > hi + cfg.open_margin), axis=1)
    ms, elevation_ms = np.array(rec["ms"]), np.array(rec["elevation_ms"])
    elevation = np.concatenate(rec["elevation_errors"] or [np.zeros(0)])
    elevation_every = np.concatenate(rec["elevation_all"] or [np.zeros(0)])

    def ratio(mask, of):
        return round(float(mask[of].mean()), 4) if of.any() else None

    def rmse(values):
        return round(float(np.sqrt(np.mean(values ** 2))), 4) if len(values) else None

    return {
        "route_m": round(route_m, 1), "scans": int(len(ms)),
        "ate_mean_m": round(float(errors.mean()), 4),
        "ate_max_m": round(float(errors.max()), 4),
        "ate_corridor_mean_m": round(float(errors[inside].mean()), 4) if inside.any() else None,
        "yaw_err_mean_deg": round(float(yaw_err.mean()), 4),
        "yaw_err_max_deg": round(float(yaw_err.max()), 4),
        "ms_per_scan_p50": round(float(np.percentile(ms, 50)), 2),
        "ms_per_scan_p95": round(float(np.percentile(ms, 95)), 2),
        "corridor_scans": int(inside.sum()),
        "corridor_flagged_ratio": ratio(degenerate, inside),
        "open_scans": int(outside.sum()),
        "open_false_flag_ratio": ratio(degenerate, outside),
        "lost_ratio": ratio(status == Status.LOST.value, np.ones_like(inside)),
        "rejected_ratio": round(1.0 - float(np.mean(rec["accepted"])), 4),
        "position_std_max_m": round(float(np.max(rec["std"])), 4),
        "odometry_only_ate_mean_m": ate(rec["odometry"]),
        "kiss_icp_odometry_ate_mean_m": ate(rec["kiss"]),
        "kiss_icp_odometry_ms_p50": round(float(np.percentile(rec["kiss_ms"], 50)), 2),
        "elevation_update_ms": round(float(np.percentile(elevation_ms, 50)), 2),
        "elevation_update_ms_p95": round(float(np.percentile(elevation_ms, 95)), 2),
        "elevation_rmse_m": rmse(elevation),
        "elevation_rmse_incl_edges_m": rmse(elevation_every),
        "elevation_cells_scored": int(len(elevation)),
        "people_detections": int(np.sum(rec["detections"])),
        "setup_s": round(load_s, 1),
    }
