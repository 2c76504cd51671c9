"""Filling the LLC observation layouts (layout.py) from simulator arrays of n robots.

Shared by the training environment (arrays bound from `mujoco.batch.Batch`) and by the
single-robot runners (`MjData` arrays with a leading axis of 1), so that both build exactly
the same vectors. Heights come from a callable `ground(xy) -> z`: the training terrain, the
twin's ground truth, or later the elevation map.
"""

from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from policies.llc import layout
from policies.observations import llc_wheel_scan_offsets
from sim.actuators import NUM_LEG
from sim.robot import constants as rc
from sim.sensors import RobotIndex

CONTACT_FORCE = 1.0  # N: a body with more external force than this is in contact
FALL_CAUSES = ("base_contact", "flipped", "low")  # robot_state's fall_causes, in order
Ground = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class RobotLayout:
    """Ids of what the observations read, in a composed model."""

    index: RobotIndex
    wheel_bodies: np.ndarray
    other_bodies: np.ndarray  # robot bodies other than the wheels and the base
    accel_adr: int
    gyro_adr: int

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> "RobotLayout":
        index = RobotIndex.from_model(model)
        wheels = np.array([model.body(n).id for n in rc.WHEEL_BODIES])
        robot = np.flatnonzero(model.body_rootid == index.base_body)
        return cls(index=index, wheel_bodies=wheels,
                   other_bodies=np.setdiff1d(robot, np.append(wheels, index.base_body)),
                   accel_adr=int(model.sensor(rc.ACCEL_SENSOR).adr[0]),
                   gyro_adr=int(model.sensor(rc.GYRO_SENSOR).adr[0]))


def quat_to_rot(q: np.ndarray) -> np.ndarray:
    """(n, 4) quaternions (w, x, y, z) -> (n, 3, 3) rotation matrices."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], axis=1)


def robot_state(qpos, qvel, cfrc_ext, rl: RobotLayout, ground: Ground) -> dict:
    """Base pose and twist (base frame), contacts, height above ground, fall flag; (n, ...)."""
    idx = rl.index
    a, d = idx.base_qpos_adr, idx.base_dof_adr
    rot = quat_to_rot(qpos[:, a + 3:a + 7])
    wheel_force = np.linalg.norm(cfrc_ext[:, rl.wheel_bodies, 3:6], axis=2)
    other_force = np.linalg.norm(cfrc_ext[:, rl.other_bodies, 3:6], axis=2)
    base_force = np.linalg.norm(cfrc_ext[:, idx.base_body, 3:6], axis=1)
    height = qpos[:, a + 2] - ground(qpos[:, a:a + 2])
    # the three ways to fall, kept apart so that a bench can tell tipping over from
    # bottoming out on an edge
    causes = {"base_contact": base_force > CONTACT_FORCE, "flipped": rot[:, 2, 2] < 0.3,
              "low": height < 0.2}
    return {"rot": rot, "v": np.einsum("nji,nj->ni", rot, qvel[:, d:d + 3]),
            "omega": qvel[:, d + 3:d + 6].copy(), "gravity": -rot[:, 2, :],
            "height": height, "wheel_force": wheel_force,
            "wheel_contact": wheel_force > CONTACT_FORCE,
            "other_contact": other_force > CONTACT_FORCE,
            "fall_causes": causes,
            "fallen": causes["base_contact"] | causes["flipped"] | causes["low"],
            "yaw": np.arctan2(rot[:, 1, 0], rot[:, 0, 0])}


_RING = llc_wheel_scan_offsets(np.zeros((1, 2)))[0]  # the pattern around one wheel


def _heights_at(qpos, rl: RobotLayout, yaw: np.ndarray, ground: Ground,
                offsets: np.ndarray) -> np.ndarray:
    """(n, k) heights (layout.py's definition) at (n, k, 2) yaw-aligned base-frame offsets."""
    a = rl.index.base_qpos_adr
    base_xy = qpos[:, a:a + 2]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    world = base_xy[:, None] + np.stack([c * offsets[..., 0] - s * offsets[..., 1],
                                         s * offsets[..., 0] + c * offsets[..., 1]], -1)
    h = qpos[:, a + 2, None] - ground(world) - layout.NOMINAL_BASE_HEIGHT
    return np.clip(h, -1.0, 1.0)


def height_scan(qpos, xpos, rl: RobotLayout, yaw: np.ndarray, ground: Ground) -> np.ndarray:
    """(n, 208) heights at the rings around the wheels (layout.py's definition)."""
    a = rl.index.base_qpos_adr
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    rel = xpos[:, rl.wheel_bodies, :2] - qpos[:, None, a:a + 2]
    # wheel centres in the yaw-aligned base frame, then the ring pattern around them
    local = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], -1)
    offsets = (local[:, :, None, :] + _RING).reshape(len(qpos), -1, 2)
    return _heights_at(qpos, rl, yaw, ground, offsets)


def teacher_observation(qpos, qvel, state: dict, rl: RobotLayout, heights, normals, actions,
                        commands, phase, friction, c1, c2) -> np.ndarray:
    """(n, teacher obs dim): noiseless proprioception, privileged state and heights."""
    q, qd = qpos[:, rl.index.qpos_adr], qvel[:, rl.index.dof_adr]
    n = len(qpos)
    return layout.concat_terms(layout.TEACHER_TERMS, {
        "angular_velocity": state["omega"], "gravity": state["gravity"],
        "leg_joint_positions": q[:, :NUM_LEG] - rc.DEFAULT_LEG_POSITIONS,
        "leg_joint_velocities": qd[:, :NUM_LEG], "wheel_velocities": qd[:, NUM_LEG:],
        "previous_actions": actions, "command": commands,
        "gait_phase": layout.phase_features(phase), "linear_velocity": state["v"],
        "wheel_contacts": state["wheel_contact"].astype(float),
        "wheel_contact_forces": state["wheel_force"] / (rl.index.mass * 9.81),
        "wheel_terrain_normals": normals.reshape(n, 12),
        "ground_friction": np.asarray(friction, float).reshape(n, 1),
        "actuator_friction": np.stack([np.broadcast_to(c1, (n,)), np.broadcast_to(c2, (n,))],
                                      1),
        "heights": heights})


def student_observation(accel, gyro, joint_q, joint_qd, actions, commands, phase,
                        heights) -> np.ndarray:
    """(n, student obs dim) from what the robot measures (already noisy where it is)."""
    return layout.concat_terms(layout.STUDENT_TERMS, {
        "imu_linear_acceleration": accel, "imu_angular_velocity": gyro,
        "leg_joint_positions": joint_q[:, :NUM_LEG] - rc.DEFAULT_LEG_POSITIONS,
        "leg_joint_velocities": joint_qd[:, :NUM_LEG], "wheel_velocities": joint_qd[:, NUM_LEG:],
        "previous_actions": actions, "command": commands,
        "gait_phase": layout.phase_features(phase), "heights": heights})
