"""World composition: a site's static twin + the robot + pedestrians, in one MuJoCo model.

`build_model(site)` composes with `mujoco.MjSpec` (usable alone or with `mujoco.batch.Batch`);
`World` runs one simulation: spawn, reset, and physics steps with the actuator model in the
loop, the pedestrians walking and the LiDARs sweeping.
"""

import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from sim.actuators import ActuatorModel, ActuatorParams
from sim.pedestrians import Pedestrians
from sim.robot import constants as rc
from sim.robot import robot_xml_path
from sim.sensors import (
    FRONT_DOME,
    REAR_DOME,
    VLP16,
    LidarScan,
    LidarSpec,
    RobotIndex,
    RotatingLidar,
)
from sim.site import Site, SiteError

_WORLD_ONLY = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)
# LiDAR columns are fired every 4th physics step (100 Hz): motion distortion is resolved to
# 10 ms (2 cm at 2 m/s) while each mj_multiRay call, whose set-up cost grows with the number
# of geoms, covers 36 deg of the sweep.
LIDAR_STEP_DIVIDER = 4
# People move at 100 Hz (1.4 cm per move at a walk): every physics step cost a ray per person.
PEOPLE_STEP_DIVIDER = 4
# Walkable surfaces of a site lie below this height of its map frame; roofs and canopies above.
GROUND_PROBE_HEIGHT = 3.5
SOLVER_ITERATIONS = 4
SOLVER_LS_ITERATIONS = 8


@contextmanager
def quiet_attach():
    """Silence MuJoCo's expected warnings about attaching the robot without a name prefix
    and about keeping the site's options (they are set explicitly in `build_spec`)."""
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(lambda message: None)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            yield
    finally:
        mujoco.set_mju_user_warning(previous)


def load_world_spec(path: Path) -> mujoco.MjSpec:
    """The site's static MJCF, with an error that names the file."""
    if not path.is_file():
        raise SiteError(f"{path}: world file not found")
    try:
        return mujoco.MjSpec.from_file(str(path))
    except Exception as err:  # MuJoCo raises ValueError with the parser's message
        raise SiteError(f"{path}: invalid MJCF: {err}") from err


def configure_physics(spec: mujoco.MjSpec) -> None:
    """The physics options every citynav model shares (site worlds and training terrains).

    400 Hz, implicit-fast integration, and a Newton solver capped at a few iterations: the
    contact problems here (wheels and feet on static ground) converge in 2-4 iterations, and
    the default of 100 only costs time.
    """
    spec.option.timestep = rc.PHYSICS_DT
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.solver = mujoco.mjtSolver.mjSOL_NEWTON
    spec.option.iterations = SOLVER_ITERATIONS
    spec.option.ls_iterations = SOLVER_LS_ITERATIONS


ROADBLOCK_PARKING_Z = -50.0  # m: where roadblocks wait, out of every sensor's reach


@dataclass(frozen=True)
class Roadblock:
    """A box that can be put in the robot's way at run time (a construction fence, a parked
    van): a mocap body parked far below the site until `World.place_roadblock`."""

    length: float = 6.0
    width: float = 0.3
    height: float = 1.2

    @staticmethod
    def body_name(index: int) -> str:
        return f"roadblock_{index}"


def build_spec(site: Site, with_people: bool = True,
               roadblocks: tuple[Roadblock, ...] = ()) -> mujoco.MjSpec:
    """Site twin + robot (at the origin; `World.reset` places it) + pedestrians + roadblocks."""
    spec = load_world_spec(site.world_path)
    configure_physics(spec)
    robot = mujoco.MjSpec.from_file(robot_xml_path())
    for key in list(robot.keys):  # the robot's own keyframe does not fit the composed qpos
        robot.delete(key)
    with quiet_attach():  # names stay unprefixed: constants.py holds them as they are
        spec.worldbody.add_frame().attach_body(robot.body(rc.BASE_BODY), "", "")
    if with_people:
        Pedestrians(site.pedestrians).add_to_spec(spec)
    for i, block in enumerate(roadblocks):
        body = spec.worldbody.add_body(name=Roadblock.body_name(i), mocap=True,
                                       pos=[0.0, 0.0, ROADBLOCK_PARKING_Z])
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, group=rc.GROUP_WORLD,
                      size=[block.length / 2, block.width / 2, block.height / 2],
                      rgba=[0.9, 0.45, 0.1, 1.0])
    return spec


def build_model(site: Site, with_people: bool = True,
                roadblocks: tuple[Roadblock, ...] = ()) -> mujoco.MjModel:
    try:
        with quiet_attach():
            return build_spec(site, with_people, roadblocks).compile()
    except SiteError:
        raise
    except Exception as err:
        raise SiteError(f"{site.world_path}: cannot compose with the robot: {err}") from err


def ground_height(model: mujoco.MjModel, data: mujoco.MjData, x: float, y: float,
                  probe_from: float = GROUND_PROBE_HEIGHT) -> float:
    """Height of the walkable surface of the static twin under (x, y); 0 where nothing is hit.

    The ray starts at `probe_from` (m, map frame), not high in the sky: under the arcade roof
    (4 m) or a tree's crown the ground, not the roof, is what a robot or a person stands on.
    """
    geomid = np.zeros(1, dtype=np.int32)
    dist = mujoco.mj_ray(model, data, np.array([x, y, probe_from]), np.array([0.0, 0.0, -1.0]),
                         _WORLD_ONLY, 1, -1, geomid)
    return probe_from - dist if dist >= 0 else 0.0


def standing_qpos(model: mujoco.MjModel, index: RobotIndex, x: float, y: float, yaw: float,
                  ground_z: float) -> np.ndarray:
    """qpos with the robot standing at the default posture over (x, y), facing yaw."""
    qpos = model.qpos0.copy()
    a = index.base_qpos_adr
    qpos[a:a + 3] = (x, y, ground_z + rc.STANDING_BASE_HEIGHT)
    qpos[a + 3:a + 7] = (np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2))
    qpos[index.qpos_adr[:12]] = rc.DEFAULT_LEG_POSITIONS
    qpos[index.qpos_adr[12:]] = 0.0
    return qpos


class World:
    """One simulation of a site: physics at 400 Hz with the actuator model in the loop."""

    def __init__(self, site: Site, actuator_params: ActuatorParams | None = None,
                 lidars: tuple[LidarSpec, ...] = (VLP16, FRONT_DOME, REAR_DOME),
                 with_people: bool = True, seed: int = 0, parallel_lidars: bool = False,
                 roadblocks: tuple[Roadblock, ...] = (), people_give_way: bool = False):
        self.site = site
        self.people_give_way = people_give_way
        self.roadblocks = roadblocks
        self.model = build_model(site, with_people, roadblocks)
        self.data = mujoco.MjData(self.model)
        self.index = RobotIndex.from_model(self.model)
        self.actuators = ActuatorModel(1, actuator_params)
        self.pedestrians = Pedestrians(site.pedestrians if with_people else ())
        self.pedestrians.bind(self.model)
        self.lidars = {s.name: RotatingLidar(s, self.model, seed + i)
                       for i, s in enumerate(lidars)}
        self.scans: dict[str, LidarScan] = {}  # the latest complete sweep of each LiDAR
        self.lidar_seconds = 0.0  # wall-clock spent casting LiDAR rays (profiling)
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="lidar") if parallel_lidars \
            else None
        self.reset()

    def reset(self, x: float | None = None, y: float | None = None,
              yaw: float | None = None) -> None:
        """Stand the robot at (x, y, yaw), by default the site's spawn; time back to 0."""
        spawn = self.site.spawn
        x = spawn.x if x is None else x
        y = spawn.y if y is None else y
        yaw = spawn.yaw if yaw is None else yaw
        mujoco.mj_resetData(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)
        z = ground_height(self.model, self.data, x, y)
        self.data.qpos[:] = standing_qpos(self.model, self.index, x, y, yaw, z)
        self.pedestrians.update(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)
        self.actuators.reset()
        for lidar in self.lidars.values():
            lidar.reset(0.0)
        self.scans = {}
        self._physics_steps = 0

    def set_targets(self, leg_positions: np.ndarray, wheel_velocities: np.ndarray) -> None:
        self.actuators.set_targets(leg_positions, wheel_velocities)

    def step(self, nstep: int = rc.SUBSTEPS_PER_LLC) -> list[LidarScan]:
        """Advance `nstep` physics steps; returns the LiDAR sweeps completed meanwhile."""
        model, data, idx = self.model, self.data, self.index
        done = []
        a = idx.base_qpos_adr
        for _ in range(nstep):
            if self._physics_steps % PEOPLE_STEP_DIVIDER == 0:
                if self.people_give_way:
                    self.pedestrians.give_way(data.qpos[a:a + 2], data.time,
                                              PEOPLE_STEP_DIVIDER * rc.PHYSICS_DT)
                self.pedestrians.update(model, data)
            q = data.qpos[idx.qpos_adr][None]
            qd = data.qvel[idx.dof_adr][None]
            data.ctrl[idx.actuator_ids] = self.actuators.motor_torques(q, qd)[0]
            data.qfrc_applied[idx.dof_adr] = self.actuators.friction_torques(qd)[0]
            kinematics_time = data.time
            mujoco.mj_step(model, data)
            self._physics_steps += 1
            if self._physics_steps % LIDAR_STEP_DIVIDER:
                continue
            done += self._fire_lidars(kinematics_time)
        return done

    def complete_sweeps(self) -> list[LidarScan]:
        """Fire the LiDAR columns due by now, from the poses of now: a sweep that ends at this
        instant completes here, not at the next step (the loop then pairs each sweep with the
        odometry of the same interval)."""
        mujoco.mj_kinematics(self.model, self.data)
        return self._fire_lidars(self.data.time)

    def _fire_lidars(self, kinematics_time: float) -> list[LidarScan]:
        """Each LiDAR fires its due columns; with a pool, all but the first on its thread
        (ray casting releases the GIL, and the LiDARs only read the model and data)."""
        tic = time.perf_counter()
        lidars = list(self.lidars.values())

        def fire(some: list[RotatingLidar]) -> list[LidarScan | None]:
            return [lidar.update(self.model, self.data, kinematics_time) for lidar in some]

        if self._pool is not None and len(lidars) > 1:
            others = self._pool.submit(fire, lidars[1:])
            scans = fire(lidars[:1]) + others.result()
        else:
            scans = fire(lidars)
        done = [scan for scan in scans if scan is not None]
        for scan in done:
            self.scans[scan.sensor] = scan
        self.lidar_seconds += time.perf_counter() - tic
        return done

    def close(self) -> None:
        """End the LiDAR thread (a World that is stepped no more)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None

    def place_roadblock(self, index: int, x: float, y: float, yaw: float) -> None:
        """Stand roadblock `index` on the ground at (x, y), its length along `yaw`."""
        mocap = self.model.body_mocapid[self.model.body(Roadblock.body_name(index)).id]
        z = ground_height(self.model, self.data, x, y)
        self.data.mocap_pos[mocap] = (x, y, z + self.roadblocks[index].height / 2)
        self.data.mocap_quat[mocap] = (np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2))

    @property
    def base_position(self) -> np.ndarray:
        a = self.index.base_qpos_adr
        return self.data.qpos[a:a + 3].copy()

    @property
    def torques(self) -> np.ndarray:
        """Motor torques of the last physics step (16,), as joint torque sensors read them."""
        return self.data.ctrl[self.index.actuator_ids].copy()
