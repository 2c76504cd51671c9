"""Simulated sensors, all from `mujoco.mj_multiRay` and MjData, each with a noise model.

- `RotatingLidar`: a spinning multi-beam LiDAR. Each azimuth column fires at its own time
  within the sweep and is cast from the sensor pose of that moment, so a moving robot gets the
  motion distortion of a real rotating sweep; points come in the sensor frame of their firing
  time with per-point timestamps. `VLP16` is the top LiDAR; `DOME` the front/rear dome LiDARs.
- `Imu`: accelerometer (with gravity) and gyroscope, white noise plus bias random walk.
- `JointEncoders`: joint positions and velocities with noise.
- `wheel_contacts`, `ground_truth_pose`, `ground_truth_twist` (scoring only).
The robot's geoms sit in geom group 1/2, which the rays never see.
"""

from dataclasses import dataclass

import mujoco
import numpy as np

from sim.robot import constants as rc


@dataclass(frozen=True)
class LidarSpec:
    name: str
    site: str
    elevations_deg: tuple[float, ...]
    azimuth_steps: int  # columns per revolution
    rate_hz: float = 10.0
    max_range: float = 100.0
    min_range: float = 0.3
    range_noise_std: float = 0.02
    dropout: float = 0.0  # probability that a return is lost


VLP16 = LidarSpec(name="top", site=rc.TOP_LIDAR_SITE,
                  elevations_deg=tuple(np.linspace(-15.0, 15.0, 16)), azimuth_steps=900,
                  max_range=100.0, range_noise_std=0.02, dropout=0.01)
# RS-Bpearl-like dome: 32 beams over 90 deg from the sensor's equator to its axis.
DOME = LidarSpec(name="dome", site=rc.FRONT_DOME_SITE,
                 elevations_deg=tuple(np.linspace(0.0, 88.0, 32)), azimuth_steps=360,
                 max_range=30.0, min_range=0.1, range_noise_std=0.02, dropout=0.01)

REAR_DOME = LidarSpec(**{**DOME.__dict__, "name": "rear_dome", "site": rc.REAR_DOME_SITE})
FRONT_DOME = LidarSpec(**{**DOME.__dict__, "name": "front_dome"})


@dataclass
class LidarScan:
    """One sweep. `points` are in the sensor frame at each point's own firing time."""

    sensor: str
    stamp: float  # sim time at the start of the sweep, s
    points: np.ndarray  # (N, 3)
    timestamps: np.ndarray  # (N,) s since `stamp`, in [0, 1/rate)
    ring: np.ndarray  # (N,) beam index
    geom_ids: np.ndarray  # (N,) geom hit (scoring and tests only)


def beam_directions(spec: LidarSpec) -> np.ndarray:
    """(azimuth_steps, beams, 3) unit vectors in the sensor frame, column by column."""
    az = np.arange(spec.azimuth_steps) * (2 * np.pi / spec.azimuth_steps)
    el = np.radians(np.array(spec.elevations_deg))
    ce, se = np.cos(el)[None, :], np.sin(el)[None, :]
    return np.stack([np.cos(az)[:, None] * ce, np.sin(az)[:, None] * ce,
                     np.broadcast_to(se, (len(az), len(el)))], axis=-1)


class RotatingLidar:
    """Accumulates a sweep over physics steps; `update` returns a scan when one completes."""

    def __init__(self, spec: LidarSpec, model: mujoco.MjModel, seed: int = 0):
        self.spec = spec
        self.site_id = model.site(spec.site).id
        self.directions = beam_directions(spec)
        self.period = 1.0 / spec.rate_hz
        self.rng = np.random.default_rng(seed)
        self.beams = len(spec.elevations_deg)
        self.reset(0.0)

    def reset(self, time: float) -> None:
        self.sweep_start = time
        self.next_column = 0
        self._chunks: list[tuple[np.ndarray, ...]] = []

    def update(self, model: mujoco.MjModel, data: mujoco.MjData,
               time: float | None = None) -> LidarScan | None:
        """Fire the columns due by `time` (default: data.time) from the current sensor pose.

        Kinematics in `data` must be those of `time` (after mj_step they are those of the
        step's start; World passes that time).
        """
        now = data.time if time is None else time
        scan = None
        if now >= self.sweep_start + self.period - 1e-9:  # float time of k physics steps
            self._fire_until(model, data, self.spec.azimuth_steps)
            scan = self._finish()
            self.reset(self.sweep_start + self.period)
        due = int(np.floor((now - self.sweep_start) / self.period * self.spec.azimuth_steps)) + 1
        self._fire_until(model, data, min(due, self.spec.azimuth_steps))
        return scan

    def _fire_until(self, model, data, end_column: int) -> None:
        if end_column <= self.next_column:
            return
        cols = slice(self.next_column, end_column)
        dirs = self.directions[cols].reshape(-1, 3)
        rot = data.site_xmat[self.site_id].reshape(3, 3)
        n = len(dirs)
        dist = np.empty(n)
        geomid = np.empty(n, dtype=np.int32)
        mujoco.mj_multiRay(model, data, data.site_xpos[self.site_id].copy(),
                           (dirs @ rot.T).ravel(), rc.LIDAR_GEOMGROUP, 1, -1, geomid, dist,
                           None, n, self.spec.max_range)
        column = np.repeat(np.arange(self.next_column, end_column), self.beams)
        ring = np.tile(np.arange(self.beams), end_column - self.next_column)
        self._chunks.append((dirs, dist, geomid, column, ring))
        self.next_column = end_column

    def _finish(self) -> LidarScan:
        spec = self.spec
        dirs, dist, geomid, column, ring = (np.concatenate(c) for c in zip(*self._chunks,
                                                                            strict=True))
        noisy = dist + self.rng.normal(0.0, spec.range_noise_std, len(dist))
        keep = (dist >= spec.min_range) & (noisy <= spec.max_range) & (geomid >= 0)
        keep &= self.rng.random(len(dist)) >= spec.dropout
        times = column[keep] * (self.period / spec.azimuth_steps)
        return LidarScan(sensor=spec.name, stamp=self.sweep_start,
                         points=dirs[keep] * noisy[keep, None], timestamps=times,
                         ring=ring[keep], geom_ids=geomid[keep])


def cast_full_scan(spec: LidarSpec, model: mujoco.MjModel, data: mujoco.MjData,
                   rng: np.random.Generator | None = None) -> LidarScan:
    """A whole sweep from the current pose at once (a static scanner: no motion distortion)."""
    lidar = RotatingLidar(spec, model, seed=int(rng.integers(1 << 31)) if rng else 0)
    lidar.reset(data.time)
    lidar._fire_until(model, data, spec.azimuth_steps)
    return lidar._finish()


@dataclass(frozen=True)
class ImuNoise:
    accel_std: float = 0.05  # m/s^2 per sample (white)
    gyro_std: float = 0.005  # rad/s per sample (white)
    accel_bias_walk: float = 0.002  # m/s^2 / sqrt(s)
    gyro_bias_walk: float = 0.0002  # rad/s / sqrt(s)


class Imu:
    """Reads MuJoCo's accelerometer and gyro at the IMU site and adds noise and drifting bias."""

    def __init__(self, model: mujoco.MjModel, noise: ImuNoise | None = None, seed: int = 0):
        self.noise = noise or ImuNoise()
        self.rng = np.random.default_rng(seed)
        self.accel_adr = model.sensor(rc.ACCEL_SENSOR).adr[0]
        self.gyro_adr = model.sensor(rc.GYRO_SENSOR).adr[0]
        self.accel_bias = np.zeros(3)
        self.gyro_bias = np.zeros(3)

    def read(self, data: mujoco.MjData, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """(linear acceleration incl. gravity, angular velocity), IMU frame, one sample."""
        n = self.noise
        self.accel_bias += self.rng.normal(0.0, n.accel_bias_walk * np.sqrt(dt), 3)
        self.gyro_bias += self.rng.normal(0.0, n.gyro_bias_walk * np.sqrt(dt), 3)
        accel = data.sensordata[self.accel_adr:self.accel_adr + 3]
        gyro = data.sensordata[self.gyro_adr:self.gyro_adr + 3]
        return (accel + self.accel_bias + self.rng.normal(0.0, n.accel_std, 3),
                gyro + self.gyro_bias + self.rng.normal(0.0, n.gyro_std, 3))


@dataclass(frozen=True)
class RobotIndex:
    """Where the robot's 16 joints, base and wheels sit in a composed model."""

    qpos_adr: np.ndarray  # (16,) in ALL_JOINTS order
    dof_adr: np.ndarray  # (16,)
    actuator_ids: np.ndarray  # (16,)
    base_body: int
    base_qpos_adr: int
    base_dof_adr: int
    wheel_geoms: np.ndarray  # (4,)
    base_geoms: np.ndarray
    mass: float

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> "RobotIndex":
        joints = [model.joint(j) for j in rc.ALL_JOINTS]
        root = model.joint(rc.ROOT_JOINT)
        base = model.body(rc.BASE_BODY).id
        return cls(qpos_adr=np.array([j.qposadr[0] for j in joints]),
                   dof_adr=np.array([j.dofadr[0] for j in joints]),
                   actuator_ids=np.array([model.actuator(a).id for a in rc.ACTUATORS]),
                   base_body=base, base_qpos_adr=int(root.qposadr[0]),
                   base_dof_adr=int(root.dofadr[0]),
                   wheel_geoms=np.array([model.geom(g).id for g in rc.WHEEL_GEOMS]),
                   base_geoms=np.array([model.geom(g).id for g in rc.BASE_GEOMS]),
                   mass=float(model.body_subtreemass[base]))


@dataclass(frozen=True)
class EncoderNoise:
    position_std: float = 0.001  # rad
    velocity_std: float = 0.05  # rad/s


class JointEncoders:
    def __init__(self, index: RobotIndex, noise: EncoderNoise | None = None, seed: int = 0):
        self.index = index
        self.noise = noise or EncoderNoise()
        self.rng = np.random.default_rng(seed)

    def read(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Noisy (positions, velocities) of the 16 joints in ALL_JOINTS order."""
        q = data.qpos[self.index.qpos_adr]
        qd = data.qvel[self.index.dof_adr]
        return (q + self.rng.normal(0.0, self.noise.position_std, q.shape),
                qd + self.rng.normal(0.0, self.noise.velocity_std, qd.shape))


def wheel_contacts(data: mujoco.MjData, index: RobotIndex) -> np.ndarray:
    """(4,) bool: is each wheel touching anything."""
    geoms = data.contact.geom[: data.ncon]
    return np.isin(index.wheel_geoms, geoms)


def base_contact(data: mujoco.MjData, index: RobotIndex) -> bool:
    """Does the base or the delivery box touch anything (a fall)."""
    return bool(np.isin(index.base_geoms, data.contact.geom[: data.ncon]).any())


def ground_truth_pose(data: mujoco.MjData, index: RobotIndex) -> tuple[np.ndarray, np.ndarray]:
    """Base position (3) and orientation quaternion (w, x, y, z) in the map frame. Scoring only."""
    a = index.base_qpos_adr
    return data.qpos[a:a + 3].copy(), data.qpos[a + 3:a + 7].copy()


def ground_truth_twist(data: mujoco.MjData, index: RobotIndex) -> tuple[np.ndarray, np.ndarray]:
    """Base linear velocity (base frame) and angular velocity (base frame). Scoring only."""
    a, qa = index.base_dof_adr, index.base_qpos_adr
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, data.qpos[qa + 3:qa + 7])
    return rot.reshape(3, 3).T @ data.qvel[a:a + 3], data.qvel[a + 3:a + 6].copy()
