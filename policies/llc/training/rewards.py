"""LLC reward terms of the paper's Supplementary ("Low-level Policy Rewards", "Regularization
Rewards"), each a small function of explicit (n, ...) arrays returning (n,) values.

Terms keep the paper's sign convention (penalties are negative or are weighted negatively in
`RewardScales`); the environment multiplies each by its scale and logs it as reward/<name>.
"""

import numpy as np

from sim import metrics

BASE_HEIGHT_TARGET = 0.55  # m
BASE_HEIGHT_TOLERANCE = 0.05  # m


def lin_vel_tracking(v_xy: np.ndarray, v_des: np.ndarray) -> np.ndarray:
    # Follow the horizontal velocity command; stand still (twice the reward) when it is zero.
    # The paper's progress bonus v_des . v is made a tent that peaks at |v_des|^2 where
    # v_des . v = |v_des|^2 and falls as fast on either side. Unbounded, it paid for
    # overshooting (an early teacher drove 1.66 m/s for 1.5); capped at |v_des|^2, a base
    # velocity that vibrates about its mean earned less than the cap unless the mean lay
    # above the command (1.15 m/s for 1.0, 2.94 for 2.5).
    standing = np.linalg.norm(v_des, axis=1) < 0.05
    still = 2.0 * np.exp(-2.0 * np.sum(v_xy**2, axis=1))
    target = np.sum(v_des**2, axis=1)
    progress = target - np.abs(np.sum(v_des * v_xy, axis=1) - target)
    moving = np.exp(-2.0 * np.sum((v_xy - v_des) ** 2, axis=1)) + progress
    return np.where(standing, still, moving)


def lin_vel_error(v_xy: np.ndarray, v_des: np.ndarray) -> np.ndarray:
    # Penalize the horizontal velocity error |v_xy - v_des| (m/s), the figure `bench llc`
    # reports. lin_vel_tracking's exp(-2 e^2) is flat near e = 0 and its progress term ignores
    # the error across the command, so it barely pays for the last 0.1-0.3 m/s: teachers
    # trotted sideways with v_x 0.1-0.3 m/s above the command. This one costs every 0.1 m/s
    # the same.
    return -np.linalg.norm(v_xy - v_des, axis=1)


def ang_vel_tracking(omega_z: np.ndarray, omega_des: np.ndarray) -> np.ndarray:
    # Follow the yaw-rate command.
    return np.exp(-2.0 * (omega_z - omega_des) ** 2)


def base_motion(v_z: np.ndarray, omega_x: np.ndarray, omega_y: np.ndarray) -> np.ndarray:
    # Penalize base motion the command does not ask for.
    return -1.25 * v_z**2 - 0.4 * np.abs(omega_x) - 0.4 * np.abs(omega_y)


def orientation(r33: np.ndarray) -> np.ndarray:
    # Squared angle between the world z axis and the base z axis (weighted negatively).
    return np.arccos(np.clip(r33, -1.0, 1.0)) ** 2


def base_height(h_base: np.ndarray) -> np.ndarray:
    # Distance of the base height from 0.55 m beyond a 5 cm tolerance (weighted negatively).
    return np.maximum(0.0, np.abs(h_base - BASE_HEIGHT_TARGET) - BASE_HEIGHT_TOLERANCE)


def torque(tau: np.ndarray) -> np.ndarray:
    # Penalize squared joint torques of all 16 joints (tau ~ electric current).
    return -np.sum(tau**2, axis=1)


def wheel_power_circulation(tau_wheels: np.ndarray, qd_wheels: np.ndarray) -> np.ndarray:
    # Penalize power that braking wheels absorb while others drive (W): teachers pushed
    # ~44 W per hind wheel against front wheels braking ~20 W each at 1.5 m/s. It leaves the
    # legs' stepping untaxed. The environment charges it on rollable ground only, as
    # wheel_split: charged on all ground, a teacher stage lost the 25 deg descent.
    return -metrics.circulating_power(tau_wheels, qd_wheels)


def idle_leg_power(leg_power: np.ndarray, prior_stepping: np.ndarray,
                   rollable: np.ndarray) -> np.ndarray:
    # Penalize positive power of the 12 leg joints (W) where the ground lets the wheels roll
    # and the gait prior does not step: a driving robot's legs only hold its weight, which
    # costs no mechanical work. Without it a teacher spent 30 W in its legs cruising at
    # 1.5 m/s on flat ground, where an earlier one spent 14 W.
    return -leg_power * (1.0 - prior_stepping) * rollable


def wheel_split(wheel_targets: np.ndarray, wheel_contact: np.ndarray,
                rollable: np.ndarray) -> np.ndarray:
    # Penalize the squared difference of the front and hind wheel velocity targets on each
    # side ((rad/s)^2, LF-LH and RF-RH) where both wheels roll on rollable ground: in rigid
    # skid-steer the two wheels of a side roll at one speed, so any split is the wheel PD
    # loops pushing against each other. A student aimed its hind wheels 0.8 rad/s above its
    # front ones at 1.5 m/s (a teacher 2.2), which cost 42 W (97 W) of circulating power;
    # reward/wheel_power_circulation, a cost on those watts, did not move it.
    front, hind = wheel_targets[:, :2], wheel_targets[:, 2:]
    rolling = wheel_contact[:, :2] & wheel_contact[:, 2:]
    return -np.sum((front - hind) ** 2 * rolling, axis=1) * rollable


def joint_motion(qd_legs: np.ndarray, qdd_legs: np.ndarray) -> np.ndarray:
    # Penalize leg joint velocities and accelerations against vibrations.
    return -np.sum(qd_legs**2 + 0.01 * qdd_legs**2, axis=1)


def action_smoothness(target: np.ndarray, target_1: np.ndarray, target_2: np.ndarray) -> np.ndarray:
    # Penalize first and second finite differences of the leg joint position targets.
    return -np.sum((target - target_1) ** 2 + (target - 2 * target_1 + target_2) ** 2, axis=1)


def joint_constraint(knee_q: np.ndarray, knee_threshold: np.ndarray) -> np.ndarray:
    # Soft limit on the knees only, so that they never flip: penalize q beyond the threshold.
    # Front knees bend negative and flip toward +, hind knees the other way: "beyond" points
    # toward zero from the threshold's side.
    sign = -np.sign(knee_threshold)
    excess = np.clip(sign * (knee_q - knee_threshold), 0.0, None)
    return -np.sum(excess**2, axis=1)


def body_contact(non_wheel_contacts: np.ndarray) -> np.ndarray:
    # Penalize every body other than the wheels that touches the environment.
    return -np.sum(non_wheel_contacts, axis=1).astype(float)


def unprompted_stepping(wheel_contact: np.ndarray, prior_stepping: np.ndarray,
                        rollable: np.ndarray) -> np.ndarray:
    # Penalize wheels in the air where the ground lets them roll and the gait prior does not
    # step (layout.stepping_fraction): the paper's robot drives on flat ground and steps only
    # where the terrain asks for it. Trained on the sideways trot without it, a teacher leaned
    # on its hind wheels for straight commands and a front wheel hopped off the ground by
    # about a centimetre (contact 0.84 on flat ground).
    airborne = np.sum(~wheel_contact, axis=1)
    return -airborne * (1.0 - prior_stepping) * rollable


def survival(n: int) -> np.ndarray:
    # Densely reward not terminating.
    return np.ones(n)
