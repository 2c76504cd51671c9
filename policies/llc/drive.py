"""`citynav drive`: the LLC alone follows a constant velocity command in a site's twin.

The robot starts at the site's spawn. Teacher observations come from simulator truth; student
observations from the simulated IMU and encoders (sim/sensors.py noise models) and heights of
the twin with 2 cm noise (the stand-in for the elevation map of the mission runner).
"""

from dataclasses import dataclass

import mujoco
import numpy as np

from policies.llc import layout, observe
from policies.llc.policy import LLCPolicy
from sim import metrics
from sim.robot import constants as rc
from sim.sensors import Imu, JointEncoders, ground_truth_twist
from sim.site import Site
from sim.world import World

HEIGHT_NOISE = 0.02
_WORLD_ONLY = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)


def twin_ground(model: mujoco.MjModel, data: mujoco.MjData, base_z_adr: int):
    """ground(xy) -> z of the static twin under each (..., 2) point, by vertical rays cast
    from 3 m above the base (under roofs and crowns, not onto them)."""
    geomid = np.zeros(1, dtype=np.int32)
    down = np.array([0.0, 0.0, -1.0])

    def ground(xy: np.ndarray) -> np.ndarray:
        flat = np.asarray(xy, float).reshape(-1, 2)
        top = float(data.qpos[base_z_adr]) + 3.0
        z = np.empty(len(flat))
        for i, (x, y) in enumerate(flat):
            d = mujoco.mj_ray(model, data, np.array([x, y, top]), down, _WORLD_ONLY, 1, -1,
                              geomid)
            z[i] = top - d if d >= 0 else 0.0
        return z.reshape(np.shape(xy)[:-1])

    return ground


@dataclass
class DriveLog:
    """50 Hz telemetry of one drive."""

    time: list
    v_base: list  # (3,) base-frame linear velocity
    omega: list  # (3,)
    positive_power: list  # W, sum over joints of [tau qdot]^+, mean over the substeps
    wheel_contacts: list  # (4,)
    position: list  # (3,)


class LLCRunner:
    """Steps a World with an LLC in the loop at 50 Hz."""

    def __init__(self, world: World, policy: LLCPolicy, seed: int = 0):
        self.world, self.policy = world, policy
        self.rl = observe.RobotLayout.from_model(world.model)
        self.imu = Imu(world.model, seed=seed)
        self.encoders = JointEncoders(self.rl.index, seed=seed + 1)
        self.rng = np.random.default_rng(seed + 2)
        self.ground = twin_ground(world.model, world.data, self.rl.index.base_qpos_adr + 2)
        self.actions = np.zeros((1, layout.NUM_ACTIONS))
        self.phase = np.zeros(1)  # gait clock (layout.GAIT_PERIOD_S)

    def observation(self, command: np.ndarray) -> np.ndarray:
        w, rl = self.world, self.rl
        d = w.data
        qpos, qvel = d.qpos[None], d.qvel[None]
        state = observe.robot_state(qpos, qvel, d.cfrc_ext[None], rl, self.ground)
        heights = observe.height_scan(qpos, d.xpos[None], rl, state["yaw"], self.ground)
        cmd = np.asarray(command, float)[None]
        if self.policy.group == "teacher":
            wheels = d.xpos[rl.wheel_bodies, :2]
            normals = np.stack([_normal(self.ground, p) for p in wheels])
            act = w.actuators
            return observe.teacher_observation(qpos, qvel, state, rl, heights, normals,
                                               self.actions, cmd, self.phase, 0.8,
                                               act.c1[0, 0], act.c2[0, 0])
        accel, gyro = self.imu.read(d, rc.LLC_DT)
        q, qd = self.encoders.read(d)
        noisy = heights + self.rng.normal(0.0, HEIGHT_NOISE, heights.shape)
        return observe.student_observation(accel[None], gyro[None], q[None], qd[None],
                                           self.actions, cmd, self.phase, noisy)

    def step(self, command: np.ndarray) -> tuple[float, dict]:
        """One 50 Hz step: observe, act, 8 physics steps; returns mean positive power."""
        self.actions = self.policy.act(self.observation(command))
        legs, wheels = layout.actions_to_targets(self.actions, np.asarray(command, float)[None],
                                                 self.phase, self.policy.lateral_lift)
        self.phase = layout.advance_phase(self.phase)
        self.world.set_targets(legs[0], wheels[0])
        power = 0.0
        for _ in range(rc.SUBSTEPS_PER_LLC):
            self.world.step(1)
            qd = self.world.data.qvel[self.rl.index.dof_adr]
            power += float(metrics.positive_power(self.world.torques, qd)) / rc.SUBSTEPS_PER_LLC
        d = self.world.data
        state = observe.robot_state(d.qpos[None], d.qvel[None], d.cfrc_ext[None], self.rl,
                                    self.ground)
        return power, state


def _normal(ground, xy: np.ndarray) -> np.ndarray:
    e = 0.05
    gx = (ground(xy + [e, 0])[()] - ground(xy - [e, 0])[()]) / (2 * e)
    gy = (ground(xy + [0, e])[()] - ground(xy - [0, e])[()]) / (2 * e)
    n = np.array([-gx, -gy, 1.0])
    return n / np.linalg.norm(n)


def drive(site: Site, command: tuple[float, float, float], seconds: float,
          controller: str = "llc", seed: int = 0) -> dict:
    """Run the LLC on a constant command from the spawn; return the drive's statistics."""
    policy = LLCPolicy.load(controller)
    world = World(site, lidars=(), with_people=False, seed=seed)
    runner = LLCRunner(world, policy, seed)
    cmd = np.asarray(command, float)
    log = DriveLog([], [], [], [], [], [])
    falls = 0
    for _ in range(int(round(seconds / rc.LLC_DT))):
        power, state = runner.step(cmd)
        _, omega = ground_truth_twist(world.data, runner.rl.index)
        log.time.append(world.data.time)
        log.v_base.append(state["v"][0])
        log.omega.append(omega)
        log.positive_power.append(power)
        log.wheel_contacts.append(state["wheel_contact"][0])
        log.position.append(world.base_position)
        if state["fallen"][0]:
            falls = 1
            break
    return summarize(log, cmd, runner.rl.index.mass, falls, controller, site.name)


def summarize(log: DriveLog, cmd: np.ndarray, mass: float, falls: int, controller: str,
              site_name: str) -> dict:
    t = np.array(log.time)
    v = metrics.lowpass(np.array(log.v_base), 1 / rc.LLC_DT)
    omega = metrics.lowpass(np.array(log.omega), 1 / rc.LLC_DT)
    pos = np.array(log.position)
    settled = t >= 1.0  # the first second is the start-up transient
    speed = metrics.speed(v)
    moving = settled & (speed > metrics.MIN_SPEED)  # from rest the COT reads ~0.5 at first
    power = np.array(log.positive_power)
    cot = power[moving] / (mass * metrics.GRAVITY * speed[moving])
    return {
        "site": site_name, "controller": controller, "command": cmd.tolist(),
        "seconds": round(float(t[-1]) if len(t) else 0.0, 2),
        "distance_m": round(float(np.sum(np.linalg.norm(np.diff(pos[:, :2], axis=0), axis=1))), 3),
        "mean_speed_mps": round(float(speed[settled].mean()), 3) if settled.any() else 0.0,
        "tracking_error_mps": round(float(metrics.tracking_error(
            v[settled], np.broadcast_to(cmd[:2], v[settled, :2].shape)).mean()), 3)
        if settled.any() else float("nan"),
        "yaw_rate_error_radps": round(float(np.abs(omega[settled, 2] - cmd[2]).mean()), 3)
        if settled.any() else float("nan"),
        "cot_mech": round(float(cot.mean()), 4) if len(cot) else float("nan"),
        "falls": falls,
        "wheel_contact_ratio": round(float(np.mean(log.wheel_contacts)), 3),
    }
