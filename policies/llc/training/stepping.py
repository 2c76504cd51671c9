"""The LLC in the loop of a `mujoco.batch.Batch` of n robots: one 50 Hz step of physics with
the actuator model, the LLC's reward terms, the student's noisy observation.

Shared by the LLC's training environment (env.py) and the HLC's full simulation
(policies/hlc/training/full_env.py), so that the HLC meets the LLC exactly as it trained.
`LLCStepping` is a mixin: the environment holds the arrays it names (bound batch fields,
the actuator model, the targets of the last steps) under these names.
"""

import numpy as np
from mujoco.batch import Batch

from policies.llc import layout, observe
from policies.llc.training import rewards
from policies.llc.training.recipe import ObservationNoise, RewardScales
from sim import metrics
from sim.actuators import NUM_LEG, ActuatorModel
from sim.robot import constants as rc
from sim.sensors import RobotIndex


def knee_limits(knee_threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """Columns of the knees among the leg joints and each knee's soft limit (the front knees
    bend negative, the hind ones positive)."""
    columns = np.array([rc.LEG_JOINTS.index(f"{leg}_KFE") for leg in rc.LEGS])
    threshold = np.array([-knee_threshold if leg[1] == "F" else knee_threshold
                          for leg in rc.LEGS])
    return columns, threshold


def weighted_terms(terms: dict[str, np.ndarray], scales: RewardScales
                   ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The reward (sum of the terms times their scales) and the weighted terms."""
    weighted = {k: getattr(scales, k) * v for k, v in terms.items()}
    return sum(weighted.values()), weighted


class LLCStepping:
    """Physics, rewards and student observations of n robots driven by the LLC."""

    num_envs: int
    batch: Batch
    rl: observe.RobotLayout
    index: RobotIndex
    qpos: np.ndarray  # bound batch fields, (n, ...)
    qvel: np.ndarray
    ctrl: np.ndarray
    qfrc_applied: np.ndarray
    actuators: ActuatorModel
    substeps: int  # physics steps per 50 Hz step
    latency: np.ndarray  # (n,) physics steps before new targets reach the actuators
    rng: np.random.Generator  # draws the sensor noise
    commands: np.ndarray  # (n, 3) the LLC's velocity commands
    phase: np.ndarray  # (n,) gait clock
    actions: np.ndarray  # (n, 16) the LLC's last actions
    leg_targets: np.ndarray  # (n, 12) joint targets of the last step, and the two before
    leg_targets_1: np.ndarray
    leg_targets_2: np.ndarray
    wheel_targets: np.ndarray  # (n, 4)
    qd_legs_prev: np.ndarray  # (n, 12) leg joint velocities at the end of the step before
    height_offset: np.ndarray  # (n,) each episode's drift of the height scan
    knee_columns: np.ndarray
    knee_threshold: np.ndarray
    positive_power: np.ndarray  # (n,) W, means over the last step's substeps
    wheel_circulation: np.ndarray
    leg_power: np.ndarray

    def _apply_targets(self, new_legs: np.ndarray, new_wheels: np.ndarray) -> np.ndarray:
        """Run one 50 Hz step of physics towards the new joint targets; keep the target
        history and the step's mean powers; return (n,) the mean of the squared torques."""
        idx = self.index
        tau_sq = np.zeros(self.num_envs)
        self.positive_power[:] = 0.0
        self.wheel_circulation[:] = 0.0
        self.leg_power[:] = 0.0
        for k in range(self.substeps):
            # the previous targets hold until each robot's command latency has passed
            fresh = (k >= self.latency)[:, None]
            self.actuators.set_targets(np.where(fresh, new_legs, self.leg_targets),
                                       np.where(fresh, new_wheels, self.wheel_targets))
            q, qd = self.qpos[:, idx.qpos_adr], self.qvel[:, idx.dof_adr]
            tau = self.actuators.motor_torques(q, qd)
            self.ctrl[:, idx.actuator_ids] = tau
            self.qfrc_applied[:, idx.dof_adr] = self.actuators.friction_torques(qd)
            self.batch.step(nstep=1)
            tau_sq += np.sum(tau**2, axis=1) / self.substeps
            self.positive_power += metrics.positive_power(tau, qd) / self.substeps
            self.wheel_circulation -= rewards.wheel_power_circulation(
                tau[:, NUM_LEG:], qd[:, NUM_LEG:]) / self.substeps
            self.leg_power += metrics.positive_power(tau[:, :NUM_LEG],
                                                     qd[:, :NUM_LEG]) / self.substeps
        self.leg_targets_2, self.leg_targets_1 = self.leg_targets_1, self.leg_targets
        self.leg_targets, self.wheel_targets = new_legs, new_wheels
        return tau_sq

    def _reward_terms(self, s: dict, tau_sq: np.ndarray, rollable: np.ndarray
                      ) -> dict[str, np.ndarray]:
        """The LLC's reward terms (unweighted) for the state `s` (observe.robot_state) after a
        step; `rollable` (n,) is 1 where the ground lets the wheels roll."""
        idx = self.index
        qd_legs = self.qvel[:, idx.dof_adr[:NUM_LEG]]
        q_legs = self.qpos[:, idx.qpos_adr[:NUM_LEG]]
        prior_stepping = layout.stepping_fraction(self.commands)
        return {
            "lin_vel_tracking": rewards.lin_vel_tracking(s["v"][:, :2], self.commands[:, :2]),
            "lin_vel_error": rewards.lin_vel_error(s["v"][:, :2], self.commands[:, :2]),
            "ang_vel_tracking": rewards.ang_vel_tracking(s["omega"][:, 2], self.commands[:, 2]),
            "base_motion": rewards.base_motion(s["v"][:, 2], s["omega"][:, 0], s["omega"][:, 1]),
            "orientation": rewards.orientation(s["rot"][:, 2, 2]),
            "base_height": rewards.base_height(s["height"]),
            "torque": -tau_sq,
            "wheel_power_circulation": -self.wheel_circulation * rollable,
            "joint_motion": rewards.joint_motion(qd_legs, (qd_legs - self.qd_legs_prev)
                                                 / rc.LLC_DT),
            "action_smoothness": rewards.action_smoothness(self.leg_targets, self.leg_targets_1,
                                                           self.leg_targets_2),
            "joint_constraint": rewards.joint_constraint(q_legs[:, self.knee_columns],
                                                         self.knee_threshold),
            "body_contact": rewards.body_contact(s["other_contact"]),
            "unprompted_stepping": rewards.unprompted_stepping(
                s["wheel_contact"], prior_stepping, rollable),
            "wheel_split": rewards.wheel_split(self.wheel_targets, s["wheel_contact"], rollable),
            "idle_leg_power": rewards.idle_leg_power(self.leg_power, prior_stepping, rollable),
            "survival": rewards.survival(self.num_envs),
        }

    def _student_observation(self, heights: np.ndarray, noise: ObservationNoise) -> np.ndarray:
        """(n, student obs dim): the IMU, encoders and height scan with the sensor noise the
        student trained with; `heights` (n, 208) noiseless (observe.height_scan)."""
        idx, rng = self.index, self.rng

        def noisy(x, std):
            return x + rng.normal(0.0, std, x.shape)

        sensordata = self.batch.bind("sensordata")
        accel = sensordata[:, self.rl.accel_adr:self.rl.accel_adr + 3]
        gyro = sensordata[:, self.rl.gyro_adr:self.rl.gyro_adr + 3]
        q, qd = self.qpos[:, idx.qpos_adr], self.qvel[:, idx.dof_adr]
        joint_noise = np.r_[np.full(NUM_LEG, noise.joint_position), np.zeros(4)]
        velocity_noise = np.r_[np.full(NUM_LEG, noise.joint_velocity),
                               np.full(4, noise.wheel_velocity)]
        offset = self.height_offset[:, None]  # the map's drift: the same under every sample
        return observe.student_observation(
            noisy(accel, noise.accel), noisy(gyro, noise.gyro), noisy(q, joint_noise),
            noisy(qd, velocity_noise), self.actions, self.commands, self.phase,
            noisy(heights + offset, noise.heights))
