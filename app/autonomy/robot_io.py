"""What the robot's onboard computer reads and commands, between the twin and the autonomy.

`Onboard` owns the robot-side pieces of the loop at 50 Hz: the IMU and the joint encoders
(noisy, from `sim.sensors`), the odometry they drive, and the LLC (student, inference side of
`policies/`) whose wheel height scan is read from the elevation map at the estimated pose.
Nothing here reads simulator ground truth; `World` is only stepped and commanded.
"""

import math
import time

import numpy as np

from app.autonomy.elevation_map import ElevationMap
from app.autonomy.odometry import Odometry, WheelKinematics
from policies.llc import layout, observe
from policies.llc.policy import LLCPolicy
from policies.observations import llc_wheel_scan_offsets
from sim import metrics
from sim.robot import constants as rc
from sim.sensors import Imu, JointEncoders
from sim.world import World


class Onboard:
    def __init__(self, world: World, policy: LLCPolicy, initial_pose: np.ndarray, seed: int = 0):
        self.world, self.policy = world, policy
        self.imu = Imu(world.model, seed=seed)
        self.encoders = JointEncoders(world.index, seed=seed + 1)
        self.kinematics = WheelKinematics()
        self.odometry = Odometry(initial=initial_pose)
        self.actions = np.zeros((1, layout.NUM_ACTIONS))
        self.phase = np.zeros(1)
        self.policy.reset()
        self.velocity = np.zeros(3)  # base frame, from the wheels (odometry)
        self.llc_seconds = 0.0  # wall-clock in observation building and inference (profiling)
        self.power_samples: list[float] = []  # W, sum_j [tau qdot]^+ per physics step

    def step(self, command: np.ndarray, pose: np.ndarray, emap: ElevationMap) -> None:
        """One 50 Hz step: read the sensors, update odometry, run the LLC, step physics."""
        # Proprioception: IMU and encoders, and the odometry they drive
        accel, gyro = self.imu.read(self.world.data, rc.LLC_DT)
        q, qd = self.encoders.read(self.world.data)
        self.velocity = self.kinematics.base_velocity(q, qd, gyro)
        self.odometry.update(gyro, self.velocity, rc.LLC_DT, accel)
        # LLC: the student's observation, its wheel scan from the elevation map
        tic = time.perf_counter()
        heights = self.wheel_heights(q, pose, emap)
        cmd = np.asarray(command, float)[None]
        obs = observe.student_observation(accel[None], gyro[None], q[None], qd[None],
                                          self.actions, cmd, self.phase, heights[None])
        self.actions = self.policy.act(obs)
        legs, wheels = layout.actions_to_targets(self.actions, cmd, self.phase,
                                                 self.policy.lateral_lift)
        self.phase = layout.advance_phase(self.phase)
        self.world.set_targets(legs[0], wheels[0])
        self.llc_seconds += time.perf_counter() - tic
        # Physics: 8 steps at 400 Hz (the LiDARs sweep meanwhile), joint power measured
        for _ in range(rc.SUBSTEPS_PER_LLC):
            self.world.step(1)
            qd = self.world.data.qvel[self.world.index.dof_adr]
            self.power_samples.append(float(metrics.positive_power(self.world.torques, qd)))

    def take_mean_power(self) -> float:
        """Mean positive mechanical power since the last call (W)."""
        mean = float(np.mean(self.power_samples)) if self.power_samples else 0.0
        self.power_samples = []
        return mean

    def wheel_heights(self, q: np.ndarray, pose: np.ndarray, emap: ElevationMap) -> np.ndarray:
        """(208,) the LLC's height scan (layout.py's definition) from the elevation map; cells
        the map does not know read as the ground the robot stands on."""
        x, y, z = pose[:3, 3]
        yaw = math.atan2(pose[1, 0], pose[0, 0])
        wheels = self.kinematics.wheel_centers(q)[:, :2]
        offsets = llc_wheel_scan_offsets(wheels).reshape(-1, 2)
        ground = emap.sample_layout(offsets, x, y, yaw)
        known = np.isfinite(ground)
        fallback = np.median(ground[known]) if known.sum() > 20 else z - layout.NOMINAL_BASE_HEIGHT
        ground = np.where(known, ground, fallback)
        return np.clip(z - ground - layout.NOMINAL_BASE_HEIGHT, -1.0, 1.0)
