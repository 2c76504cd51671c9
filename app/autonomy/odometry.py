"""Odometry: the pose prior for LiDAR localization, from the IMU and the joint encoders.

The attitude integrates the gyro and is pulled towards the gravity direction the accelerometer
reads when the robot is not accelerating hard (a complementary filter: roll and pitch stay
bounded, yaw drifts with the gyro bias). The base velocity comes from the wheels through the
leg kinematics (`WheelKinematics`): a wheel on the ground does not slip at its contact point,
so the base moves opposite to that point's velocity relative to the base. Position integrates
that velocity in the odometry frame. `Odometry.increment()` returns the motion since the last
call (one per LiDAR scan) with its covariance, for the localizer's prior.
"""

from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from sim.robot import constants as rc
from sim.robot import robot_xml_path

GRAVITY = 9.81


@dataclass(frozen=True)
class OdometryConfig:
    tilt_gain: float = 1.0
    """1/s: how fast roll and pitch converge to the accelerometer's gravity direction."""
    max_accel_deviation: float = 1.5
    """m/s^2: the accelerometer is trusted only while |accel| is this close to g."""
    velocity_std: float = 0.05
    """m/s: white noise of the wheel velocity estimate (covariance growth)."""
    velocity_scale_std: float = 0.03
    """relative: slip and wheel-radius error, as a fraction of the distance travelled
    (correlated over an increment)."""
    yaw_rate_std: float = 0.005
    """rad/s: gyro noise plus bias uncertainty (covariance growth)."""


@dataclass(frozen=True)
class OdometryIncrement:
    """Motion of the base between two calls of `Odometry.increment`."""

    delta: np.ndarray
    """(4, 4) pose of the base now, in the base frame of the previous call."""
    covariance: np.ndarray
    """(6, 6) covariance of (x, y, z, roll, pitch, yaw) of `delta`."""
    dt: float
    """seconds covered."""


def se3(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = rotation
    out[:3, 3] = translation
    return out


class Odometry:
    """Dead reckoning of the base pose in an odometry frame (starts at identity)."""

    def __init__(self, config: OdometryConfig | None = None, initial: np.ndarray | None = None):
        self.config = config or OdometryConfig()
        start = np.eye(4) if initial is None else np.asarray(initial, dtype=float)
        self.rotation = start[:3, :3].copy()
        self.position = start[:3, 3].copy()
        self._mark = self.pose
        self._cov = np.zeros(6)
        self._elapsed = 0.0

    @property
    def pose(self) -> np.ndarray:
        """(4, 4) base pose in the odometry frame."""
        return se3(self.rotation, self.position)

    def update(self, gyro: np.ndarray, velocity: np.ndarray, dt: float,
               accel: np.ndarray | None = None) -> None:
        """One sample: gyro (rad/s) and base velocity (m/s), both in the base frame."""
        cfg = self.config
        # Integrate the attitude over the sample; position uses the mid-sample attitude
        half = Rotation.from_rotvec(np.asarray(gyro) * dt / 2).as_matrix()
        mid = self.rotation @ half
        self.position = self.position + mid @ np.asarray(velocity) * dt
        self.rotation = mid @ half
        # Pull roll and pitch towards the gravity direction of a quiet accelerometer
        if accel is not None and abs(np.linalg.norm(accel) - GRAVITY) < cfg.max_accel_deviation:
            up_measured = np.asarray(accel) / np.linalg.norm(accel)
            up_estimated = self.rotation[2]  # world z in the base frame
            correction = np.cross(up_measured, up_estimated) * min(cfg.tilt_gain * dt, 1.0)
            self.rotation = self.rotation @ Rotation.from_rotvec(correction).as_matrix()
        # Grow the covariance of the running increment (white part; the scale part at the end)
        self._cov[:3] += (cfg.velocity_std * dt) ** 2
        self._cov[3:] += (cfg.yaw_rate_std * dt) ** 2
        self._elapsed += dt

    def increment(self) -> OdometryIncrement:
        """The motion since the previous call, and start a new one."""
        now = self.pose
        delta = np.linalg.inv(self._mark) @ now
        scale = (self.config.velocity_scale_std * np.linalg.norm(delta[:3, 3])) ** 2
        cov = self._cov + np.array([scale, scale, scale, 0.0, 0.0, 0.0])
        out = OdometryIncrement(delta=delta, covariance=np.diag(cov), dt=self._elapsed)
        self._mark, self._cov, self._elapsed = now, np.zeros(6), 0.0
        return out


class WheelKinematics:
    """Base velocity from joint encoders, through the robot's own kinematic model."""

    def __init__(self, xml_path: str | None = None):
        self.model = mujoco.MjModel.from_xml_path(xml_path or robot_xml_path())
        self.data = mujoco.MjData(self.model)
        joints = [self.model.joint(j) for j in rc.ALL_JOINTS]
        self.qpos_adr = np.array([j.qposadr[0] for j in joints])
        self.dof_adr = np.array([j.dofadr[0] for j in joints])
        self.wheel_bodies = [self.model.body(b).id for b in rc.WHEEL_BODIES]
        self.wheel_axes = [self.model.jnt_axis[self.model.joint(j).id].copy()
                           for j in rc.WHEEL_JOINTS]
        self.root_adr = int(self.model.joint(rc.ROOT_JOINT).qposadr[0])
        self._jacp = np.zeros((3, self.model.nv))

    def wheel_centers(self, joint_positions: np.ndarray) -> np.ndarray:
        """(4, 3) wheel centres in the base frame for 16 (or 12 leg) joint positions."""
        self._set(joint_positions, np.zeros(len(rc.ALL_JOINTS)))
        return np.array([self.data.xpos[b] for b in self.wheel_bodies])

    def base_velocity(self, joint_positions: np.ndarray, joint_velocities: np.ndarray,
                      gyro: np.ndarray, contacts: np.ndarray | None = None,
                      gravity_base: np.ndarray | None = None) -> np.ndarray:
        """(3,) base-frame velocity that keeps the wheels in contact from slipping.

        joint_* in ALL_JOINTS order; `gravity_base`: unit 'down' in the base frame (default
        -z); `contacts`: (4,) bool, wheels assumed on the ground (default all).
        """
        self._set(joint_positions, joint_velocities)
        down = np.array([0.0, 0.0, -1.0]) if gravity_base is None else np.asarray(gravity_base)
        on_ground = np.ones(4, bool) if contacts is None else np.asarray(contacts, bool)
        if not on_ground.any():
            on_ground[:] = True  # airborne: the best guess is still the wheels' motion
        estimates = []
        for body, axis_local, touching in zip(self.wheel_bodies, self.wheel_axes, on_ground,
                                              strict=True):
            if not touching:
                continue
            # Contact point: the wheel rim point lowest along gravity
            axis = self.data.xmat[body].reshape(3, 3) @ axis_local
            radial = down - axis * (down @ axis)
            point = self.data.xpos[body] + rc.WHEEL_RADIUS * radial / np.linalg.norm(radial)
            # Velocity of that rim point relative to the base, from the joint velocities
            mujoco.mj_jac(self.model, self.data, self._jacp, None, point, body)
            relative = self._jacp @ self.data.qvel
            # No slip: base velocity + omega x r + relative velocity = 0
            estimates.append(-(relative + np.cross(gyro, point)))
        return np.mean(estimates, axis=0)

    def _set(self, q: np.ndarray, qd: np.ndarray) -> None:
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        self.data.qpos[:] = self.model.qpos0
        root = self.root_adr  # the base at the origin: the base frame is the world frame
        self.data.qpos[root:root + 7] = (0, 0, 0, 1, 0, 0, 0)
        self.data.qpos[self.qpos_adr[:len(q)]] = q
        self.data.qvel[:] = 0.0
        self.data.qvel[self.dof_adr[:len(qd)]] = qd
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)
