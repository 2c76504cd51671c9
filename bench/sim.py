"""`citynav bench sim`: physics real-time factor and LiDAR costs on a site, robot standing."""

import time

import mujoco
import mujoco.batch

from sim.actuators import ActuatorModel
from sim.robot import constants as rc
from sim.sensors import FRONT_DOME, VLP16, RobotIndex, cast_full_scan
from sim.site import load_site
from sim.world import World, ground_height, standing_qpos


def _batch_realtime_factor(world: World, nsim: int, seconds: float) -> float:
    """Sim-seconds per wall-second, summed over `nsim` robots stepped on 2 threads.

    The actuator model runs in Python on all robots between physics steps, as in training.
    """
    model = world.model
    idx = RobotIndex.from_model(model)
    batch = mujoco.batch.Batch(model, nsim, nthread=2, persistent=True)
    spawn = world.site.spawn
    z = ground_height(model, world.data, spawn.x, spawn.y)
    batch.bind("qpos")[:] = standing_qpos(model, idx, spawn.x, spawn.y, spawn.yaw, z)
    batch.forward()
    qpos, qvel, ctrl = batch.bind("qpos"), batch.bind("qvel"), batch.bind("ctrl")
    actuators = ActuatorModel(nsim)
    steps = int(seconds / rc.PHYSICS_DT)
    start = time.perf_counter()
    for _ in range(steps):
        ctrl[:, idx.actuator_ids] = actuators.motor_torques(qpos[:, idx.qpos_adr],
                                                            qvel[:, idx.dof_adr])
        batch.step(nstep=1)
    return nsim * seconds / (time.perf_counter() - start)


def _single_realtime_factor(world: World, seconds: float) -> float:
    world.reset()
    start = time.perf_counter()
    world.step(int(seconds / rc.PHYSICS_DT))
    return seconds / (time.perf_counter() - start)


def _lidar_ms(world: World, spec, repeats: int) -> tuple[float, int]:
    world.reset()
    start = time.perf_counter()
    for _ in range(repeats):
        scan = cast_full_scan(spec, world.model, world.data)
    return 1000 * (time.perf_counter() - start) / repeats, len(scan.points)


def run_sim_bench(site_name: str, maps_dir, quick: bool = False) -> dict:
    site = load_site(site_name, maps_dir)
    sim_seconds = 2.0 if quick else 10.0
    # Physics only (no LiDAR rays): the real-time factor of the simulation itself.
    physics = World(site, lidars=())
    rtf_batch = _batch_realtime_factor(physics, nsim=2, seconds=sim_seconds)
    rtf_single = _single_realtime_factor(physics, sim_seconds)
    sensing = World(site)
    rtf_sensing = _single_realtime_factor(sensing, sim_seconds / 2)
    repeats = 5 if quick else 20
    top_ms, top_points = _lidar_ms(sensing, VLP16, repeats)
    dome_ms, dome_points = _lidar_ms(sensing, FRONT_DOME, repeats)
    pos = physics.base_position
    return {
        "site": site.name,
        "realtime_factor": round(rtf_batch, 2),
        "realtime_factor_single": round(rtf_single, 2),
        "realtime_factor_with_lidars": round(rtf_sensing, 2),
        "lidar_ms_per_scan": round(top_ms, 2),
        "lidar_points_per_scan": top_points,
        "dome_lidar_ms_per_scan": round(dome_ms, 2),
        "dome_points_per_scan": dome_points,
        "robot_mass_kg": round(physics.index.mass, 2),
        "standing_base_height_m": round(float(pos[2] - ground_height(
            physics.model, physics.data, pos[0], pos[1])), 3),
        "ngeom": int(physics.model.ngeom),
        "physics_dt_s": rc.PHYSICS_DT,
        "sim_seconds": sim_seconds,
        "threads": 2,
        "note": "realtime_factor: 2 robots in mujoco.batch.Batch on 2 threads, actuator model "
                "in the loop, summed sim-seconds per wall-second",
    }


if __name__ == "__main__":
    print(run_sim_bench("default", None, quick=True))  # noqa: T201
