"""Actuator model of the paper's Supplementary ("Modeling Actuators"), vectorized over robots.

Legs: PD tracking of joint position targets. Wheels: velocity tracking (D term only). Both are
limited by a torque-speed envelope (full torque up to 80 % of the speed limit, falling linearly
to zero at the limit), then joint friction is added: Coulomb -C1 * qdot and stick
-C2 * sign(qdot), with per-robot constants that training randomizes. Targets can reach the
actuators with a latency of a whole number of physics steps.
"""

from collections import deque
from dataclasses import dataclass

import numpy as np

from sim.robot import constants as rc

NUM_LEG = len(rc.LEG_JOINTS)
NUM_JOINTS = len(rc.ALL_JOINTS)
_ENVELOPE_KNEE = 0.8  # fraction of the speed limit where the torque starts to fall off


@dataclass(frozen=True)
class ActuatorParams:
    """Nominal actuator constants; every field can be randomized per robot."""

    leg_kp: float = 180.0  # Nm/rad
    leg_kd: float = 4.0  # Nms/rad
    wheel_kd: float = 6.0  # Nms/rad
    leg_torque_limit: float = rc.LEG_TORQUE_LIMIT
    wheel_torque_limit: float = rc.WHEEL_TORQUE_LIMIT
    speed_limit: float = rc.JOINT_SPEED_LIMIT
    coulomb_c1: float = 0.05  # Nms/rad
    stick_c2: float = 0.2  # Nm
    latency_steps: int = 0  # physics steps between a command and its effect


def _per_joint(leg_value: np.ndarray, wheel_value: np.ndarray) -> np.ndarray:
    return np.concatenate([np.repeat(leg_value[:, None], NUM_LEG, 1),
                           np.repeat(wheel_value[:, None], NUM_JOINTS - NUM_LEG, 1)], axis=1)


class ActuatorModel:
    """Torques for `num_robots` robots from joint states and (delayed) targets.

    Arrays are (num_robots, 16) in the order of `constants.ALL_JOINTS`: 12 leg joints, 4 wheels.
    """

    def __init__(self, num_robots: int = 1, params: ActuatorParams | None = None):
        self.num_robots = num_robots
        self.params = params or ActuatorParams()
        ones = np.ones(num_robots)
        p = self.params
        self.kp = _per_joint(p.leg_kp * ones, 0.0 * ones)
        self.kd = _per_joint(p.leg_kd * ones, p.wheel_kd * ones)
        self.torque_limit = _per_joint(p.leg_torque_limit * ones, p.wheel_torque_limit * ones)
        self.speed_limit = p.speed_limit
        self.c1 = np.full((num_robots, NUM_JOINTS), p.coulomb_c1)
        self.c2 = np.full((num_robots, NUM_JOINTS), p.stick_c2)
        self.latency_steps = p.latency_steps
        self.reset()

    def reset(self, position_targets: np.ndarray | None = None) -> None:
        """Forget queued commands; hold the default posture with wheels still."""
        q = rc.DEFAULT_LEG_POSITIONS if position_targets is None else position_targets
        self.position_target = np.broadcast_to(q, (self.num_robots, NUM_LEG)).copy()
        self.velocity_target = np.zeros((self.num_robots, NUM_JOINTS - NUM_LEG))
        self._queue: deque = deque()

    def set_targets(self, leg_positions: np.ndarray, wheel_velocities: np.ndarray) -> None:
        """Command joint position targets (12) and wheel velocity targets (4) per robot."""
        wheel = np.clip(wheel_velocities, -self.speed_limit, self.speed_limit)
        self._queue.append((np.array(leg_positions, dtype=float, ndmin=2),
                            np.array(wheel, dtype=float, ndmin=2), self.latency_steps))

    def _advance_queue(self) -> None:
        # A command takes effect once it has waited `latency_steps` physics steps.
        while self._queue and self._queue[0][2] <= 0:
            self.position_target, self.velocity_target, _ = self._queue.popleft()
        self._queue = deque((q, v, n - 1) for q, v, n in self._queue)

    def motor_torques(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Motor torques for one physics step (what a joint torque sensor reads); (n, 16)."""
        self._advance_queue()
        q_err = np.zeros_like(q)
        q_err[:, :NUM_LEG] = self.position_target - q[:, :NUM_LEG]
        qd_target = np.zeros_like(qd)
        qd_target[:, NUM_LEG:] = self.velocity_target
        tau_motor = self.kp * q_err + self.kd * (qd_target - qd)
        return clip_torque_speed(tau_motor, qd, self.torque_limit, self.speed_limit)

    def friction_torques(self, qd: np.ndarray) -> np.ndarray:
        """Joint friction torques; (n, 16)."""
        return joint_friction(qd, self.c1, self.c2)


def clip_torque_speed(tau: np.ndarray, qd: np.ndarray, torque_limit: np.ndarray,
                      speed_limit: float) -> np.ndarray:
    """Torque-speed envelope: no motor torque that drives a joint beyond its speed limit."""
    knee = _ENVELOPE_KNEE * speed_limit
    fall = np.clip((speed_limit - np.abs(qd)) / (speed_limit - knee), 0.0, 1.0)
    driving_up = np.where(qd > 0, fall, 1.0)  # the limit in +qd applies to positive torque
    driving_down = np.where(qd < 0, fall, 1.0)
    return np.clip(tau, -torque_limit * driving_down, torque_limit * driving_up)


def joint_friction(qd: np.ndarray, c1: np.ndarray, c2: np.ndarray) -> np.ndarray:
    """Coulomb -C1 * qdot plus stick -C2 * sign(qdot), as the paper writes them."""
    return -c1 * qd - c2 * np.sign(qd)
