"""`citynav bench spl`: SPL of a navigator on held-out generated worlds, in full simulation.

The paper's "Validation of Our Approach": paths of 5-20 m on the navigation graphs of worlds
never trained on (policies/hlc/episodes.py), one waypoint at the path's end (WP1 = WP2 =
goal), success when the base comes within 0.5 m of it within 60 s; SPL with l_i the graph's
shortest distance and p_i the horizontal distance the true base travelled, per length bin
(5-10 m, 10-20 m). Always MuJoCo with the committed LLC (policies/hlc/training/full_env.py)
and the moving boxes of the HLC's training task; an episode ends at its success, a fall, or
the time limit; a collision (a body other than a wheel touching the world) is counted and the
episode goes on.

Navigators: `hlc` (the committed HLC, scans from the world's true heights, the LLC's hidden
state from the simulation) and `planner` (the conventional navigator on a perfect elevation
map, bench/spl_planner.py). For the HLC the same episodes are also scored in the surrogate of
its first training stage (spl_surrogate_*), so that the sim-to-sim gap shows (spl_gap_*:
surrogate minus full simulation).

The episodes of one world run together in one batch; worlds fan out over local processes,
or over a Ray cluster (`--ray-address`).
"""

import logging
import os
import time
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from itertools import groupby
from pathlib import Path

import numpy as np
import torch

from policies.hlc.episodes import EpisodeResult, EpisodeSpec, held_out_episodes, spl_summary
from policies.hlc.training.full_env import FullSimConfig, FullSimEnv
from sim.robot import constants as rc
from sim.wfc_world import GeneratedWorld

NAVIGATORS = ("hlc", "planner")
ABLATIONS = ("memoryless",)
GOAL_RADIUS = 0.5  # m
TIME_LIMIT_S = 60.0
MAX_BOXES = 3  # moving boxes per robot, as the HLC's training task (navigation_env.TaskConfig)
PER_WORLD = 8  # episodes batched in one world's simulation
DEFAULT_EPISODES = 200
QUICK_WORLDS, QUICK_PER_WORLD = 2, 4
HLC_TIMING_CALLS, HLC_TIMING_WARMUP = 300, 30
REPO = Path(__file__).resolve().parents[1]
log = logging.getLogger(__name__)


class SplBenchError(Exception):
    """A bench that cannot run as asked (unknown navigator, no Ray, no HLC checkpoint)."""


@dataclass(frozen=True)
class WorldTask:
    """The episodes of one world, for one worker."""

    world_seed: int
    specs: tuple[EpisodeSpec, ...]
    navigator: str
    memoryless: bool = False
    physics_dt: float = rc.PHYSICS_DT
    time_limit_s: float = TIME_LIMIT_S
    hlc_checkpoint: Path | None = None  # None: the committed HLC


@dataclass
class WorldOutcome:
    results: list[EpisodeResult]
    navigator_s: float = 0.0  # wall time spent in the navigator
    navigator_calls: int = 0  # robot-steps it decided
    sim_s: float = 0.0  # wall time of the simulation steps
    robot_steps: int = 0  # HLC steps simulated, summed over robots (finished ones too)
    wall_s: float = 0.0
    per_episode: list[dict] = field(default_factory=list)


# --- navigators ------------------------------------------------------------------------


def hlc_scan(env: FullSimEnv) -> np.ndarray:
    """(n, 651) heights of the HLC's scan points relative to the ground under each robot."""
    from policies.hlc.layout import scan_points

    xy, yaw = env.xy, env.yaw
    under = env.heights(xy[:, None])[:, 0]
    return env.heights(scan_points(xy, yaw)) - under[:, None]


class HLCDriver:
    """The committed HLC for n robots: its observer fed from simulator truth."""

    name = "hlc"

    def __init__(self, num_robots: int, memoryless: bool = False,
                 checkpoint: Path | None = None):
        from policies.hlc.observation import HLCObserver
        from policies.hlc.policy import HLCPolicy

        self.observer = HLCObserver(num_robots, memoryless=memoryless)
        self.policy = HLCPolicy.load(checkpoint, num_robots=num_robots)
        self.goals = np.zeros((num_robots, 2))

    def reset(self, env: FullSimEnv, goals: np.ndarray) -> None:
        self.goals = np.asarray(goals, float).copy()
        self.observer.reset(np.arange(env.num_envs), env.xy, env.yaw)

    def commands(self, env: FullSimEnv, active: np.ndarray, t: float) -> np.ndarray:
        obs = self.observer.observe(hlc_scan(env), env.xy, env.yaw, self.goals, self.goals,
                                    env.llc_hidden)
        commands = self.policy.act(obs)
        self.observer.record_action(commands)
        return commands


def make_driver(navigator: str, num_robots: int, memoryless: bool,
                checkpoint: Path | None = None):
    if navigator == "hlc":
        return HLCDriver(num_robots, memoryless, checkpoint)
    if navigator == "planner":
        from bench.spl_planner import PlannerDriver

        return PlannerDriver(num_robots)
    raise SplBenchError(f"unknown navigator {navigator!r}; choose one of {', '.join(NAVIGATORS)}")


# --- one world's episodes --------------------------------------------------------------


def run_world(task: WorldTask) -> WorldOutcome:
    """Run the episodes of one world together until each has succeeded, fallen or timed out."""
    torch.set_num_threads(1)
    start_wall = time.perf_counter()
    specs, n = task.specs, len(task.specs)
    world = GeneratedWorld.generate(task.world_seed)
    env = FullSimEnv(world, n, FullSimConfig(physics_dt=task.physics_dt, max_boxes=MAX_BOXES,
                                             seed=task.world_seed))
    env.reset(np.arange(n), np.array([s.start for s in specs]),
              np.array([s.box_seed for s in specs]))
    driver = make_driver(task.navigator, n, task.memoryless, task.hlc_checkpoint)
    goals = np.array([s.goal for s in specs])
    driver.reset(env, goals)
    out = WorldOutcome(results=[])
    active = np.ones(n, bool)
    travelled, ended_at = np.zeros(n), np.full(n, task.time_limit_s)
    success, fell, collided = np.zeros(n, bool), np.zeros(n, bool), np.zeros(n, bool)
    previous = env.xy
    for k in range(int(round(task.time_limit_s / rc.HLC_DT))):
        tic = time.perf_counter()
        commands = np.zeros((n, 3))
        commands[active] = driver.commands(env, active, k * rc.HLC_DT)[active]
        out.navigator_s += time.perf_counter() - tic
        out.navigator_calls += int(active.sum())
        tic = time.perf_counter()
        env.step(commands)
        out.sim_s += time.perf_counter() - tic
        out.robot_steps += n
        xy = env.xy
        travelled[active] += np.linalg.norm(xy - previous, axis=1)[active]
        previous = xy
        collided |= env.collided & active
        fell_now = env.fallen & active
        reached = (np.linalg.norm(xy - goals, axis=1) < GOAL_RADIUS) & active & ~fell_now
        fell |= fell_now
        success |= reached
        ended_at[fell_now | reached] = (k + 1) * rc.HLC_DT
        active &= ~(fell_now | reached)
        if not active.any():
            break
    out.results = [EpisodeResult(success=bool(success[i]), path_length_m=float(travelled[i]),
                                 time_s=float(ended_at[i]), fell=bool(fell[i]),
                                 collided=bool(collided[i])) for i in range(n)]
    out.wall_s = time.perf_counter() - start_wall
    return out


# --- fan-out ---------------------------------------------------------------------------


def world_tasks(specs: list[EpisodeSpec], navigator: str, memoryless: bool,
                physics_dt: float = rc.PHYSICS_DT, hlc_checkpoint: Path | None = None
                ) -> list[WorldTask]:
    """One task per world, its episodes in order (held_out_episodes lists them by world)."""
    return [WorldTask(seed, tuple(group), navigator, memoryless, physics_dt,
                      hlc_checkpoint=hlc_checkpoint)
            for seed, group in groupby(specs, key=lambda s: s.world_seed)]


def _run_local(tasks: list[WorldTask], workers: int) -> Iterable[tuple[int, WorldOutcome]]:
    if workers <= 1:  # in this process: no start-up, and tracebacks stay readable
        for k, task in enumerate(tasks):
            yield k, run_world(task)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_world, task): k for k, task in enumerate(tasks)}
        for future in as_completed(futures):
            yield futures[future], future.result()


def _run_ray(tasks: list[WorldTask], address: str) -> Iterable[tuple[int, WorldOutcome]]:
    try:
        import ray
    except ImportError as err:
        raise SplBenchError("--ray-address needs Ray, which is not installed: pip install ray "
                            "(or pip install 'citynav[ray]')") from err
    # the code travels with the tasks; every node needs the project's Python packages
    ray.init(address=address, ignore_reinit_error=True, runtime_env={
        "working_dir": str(REPO), "excludes": [".git", ".venv", "maps", "data", "docs"]})
    remote = ray.remote(num_cpus=1)(run_world)
    pending = {remote.remote(task): k for k, task in enumerate(tasks)}
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            yield pending.pop(ref), ray.get(ref)


def run_tasks(tasks: list[WorldTask], workers: int, ray_address: str | None,
              progress: Callable[[str], None]) -> list[WorldOutcome]:
    outcomes: list[WorldOutcome | None] = [None] * len(tasks)
    runs = _run_ray(tasks, ray_address) if ray_address else _run_local(tasks, workers)
    for finished, (k, outcome) in enumerate(runs, 1):
        outcomes[k] = outcome
        ok = sum(r.success for r in outcome.results)
        progress(f"world {tasks[k].world_seed}: {ok}/{len(outcome.results)} reached "
                 f"({finished}/{len(tasks)} worlds, {outcome.wall_s:.0f} s)")
    return [o for o in outcomes if o is not None]


# --- the HLC's own figures -------------------------------------------------------------


def hlc_step_ms(memoryless: bool = False, checkpoint: Path | None = None,
                calls: int = HLC_TIMING_CALLS) -> float:
    """ms per HLC decision for one robot on one torch thread: the observation update (scan
    history, position buffer, waypoints) and the network's inference; the scan itself is
    given, as the elevation map's sample is on the robot."""
    from policies.hlc.layout import scan_points
    from policies.hlc.observation import HLCObserver
    from policies.hlc.policy import HLCPolicy

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        spec = held_out_episodes(1)[0]
        world = GeneratedWorld.generate(spec.world_seed)
        observer = HLCObserver(1, memoryless=memoryless)
        policy = HLCPolicy.load(checkpoint, num_robots=1)
        xy, yaw = np.array([spec.start[:2]]), np.array([spec.start[2]])
        observer.reset(np.arange(1), xy, yaw)
        goal = np.array([spec.goal])
        hidden = np.zeros((1, 256), np.float32)
        scan = world.height(scan_points(xy, yaw)) - world.height(xy)[:, None]
        times = []
        for _ in range(calls + HLC_TIMING_WARMUP):
            tic = time.perf_counter()
            commands = policy.act(observer.observe(scan, xy, yaw, goal, goal, hidden))
            observer.record_action(commands)
            times.append(time.perf_counter() - tic)
            xy = xy + 0.05 * np.array([[np.cos(yaw[0]), np.sin(yaw[0])]])  # the buffer moves
        return float(np.median(times[HLC_TIMING_WARMUP:]) * 1e3)
    finally:
        torch.set_num_threads(threads)


def surrogate_figures(specs: list[EpisodeSpec], memoryless: bool,
                      checkpoint: Path | None = None) -> dict:
    """The same episodes in the surrogate of the HLC's first stage (policies/hlc/training/
    surrogate_env.py), as spl_surrogate_* / success_surrogate_*; {} where it has no episode
    runner."""
    try:
        from policies.hlc.training.surrogate_env import run_surrogate_episodes
    except ImportError:
        return {}
    from policies.hlc.policy import HLCPolicy

    policy = HLCPolicy.load(checkpoint, num_robots=len(specs))
    results = run_surrogate_episodes(policy, specs, memoryless, time_limit_s=TIME_LIMIT_S,
                                     max_boxes=MAX_BOXES, goal_radius=GOAL_RADIUS)
    summary = spl_summary(specs, results)
    return {f"{kind}_surrogate_{b}": summary[f"{kind}_{b}"]
            for kind in ("spl", "success") for b in ("5_10", "10_20")}


# --- the bench -------------------------------------------------------------------------


def run_spl_bench(navigator: str = "hlc", episodes: int | None = None, quick: bool = False,
                  ablation: str | None = None, ray_address: str | None = None,
                  workers: int | None = None, physics_dt: float = rc.PHYSICS_DT,
                  hlc_checkpoint: Path | None = None,
                  progress: Callable[[str], None] | None = None) -> dict:
    if navigator not in NAVIGATORS:
        raise SplBenchError(f"unknown navigator {navigator!r}; choose one of "
                            f"{', '.join(NAVIGATORS)}")
    if ablation not in (None, *ABLATIONS):
        raise SplBenchError(f"unknown ablation {ablation!r}; choose one of {', '.join(ABLATIONS)}")
    if hlc_checkpoint is not None and navigator != "hlc":
        raise SplBenchError(f"a checkpoint is the HLC's; the {navigator} takes none")
    if ablation and navigator != "hlc":
        raise SplBenchError(f"--ablation {ablation} is an ablation of the HLC, not of the "
                            f"{navigator}")
    memoryless = ablation == "memoryless"
    say = progress or log.info  # stderr, through the command line's logging
    per_world = QUICK_PER_WORLD if quick else PER_WORLD
    count = episodes or (QUICK_WORLDS * QUICK_PER_WORLD if quick else DEFAULT_EPISODES)
    specs = held_out_episodes(count, per_world)
    tasks = world_tasks(specs, navigator, memoryless, physics_dt, hlc_checkpoint)
    workers = min(workers or os.cpu_count() or 1, len(tasks))
    say(f"bench spl: {navigator}{' (' + ablation + ')' if ablation else ''}, {len(specs)} "
        f"episodes on {len(tasks)} worlds, "
        f"{'Ray at ' + ray_address if ray_address else f'{workers} processes'}")
    tic = time.perf_counter()
    outcomes = run_tasks(tasks, workers, ray_address, say)
    wall = time.perf_counter() - tic
    results = [r for o in outcomes for r in o.results]
    summary = spl_summary(specs, results)
    reached = [r for r in results if r.success]
    nav_calls = sum(o.navigator_calls for o in outcomes)
    report = {
        "navigator": navigator, "ablation": ablation, "episodes": len(results),
        **{k: round(v, 3) if isinstance(v, float) else v for k, v in summary.items()},
        "collisions": sum(r.collided for r in results),
        "falls": sum(r.fell for r in results),
        "timeouts": sum(not r.success and not r.fell for r in results),
        "mean_speed_mps": round(float(np.mean([r.path_length_m / r.time_s for r in reached])), 3)
        if reached else float("nan"),
        "navigator_step_ms": round(1e3 * sum(o.navigator_s for o in outcomes)
                                   / max(nav_calls, 1), 3),
        "sim_real_time_factor_per_robot": round(
            sum(o.robot_steps for o in outcomes) * rc.HLC_DT
            / max(sum(o.sim_s for o in outcomes), 1e-9), 2),
        "physics_hz": round(1 / physics_dt),
        "wall_s": round(wall, 1),
    }
    if navigator == "hlc":
        report["hlc_step_ms"] = round(hlc_step_ms(memoryless, hlc_checkpoint), 3)
        surrogate = surrogate_figures(specs, memoryless, hlc_checkpoint)
        report.update({k: round(v, 3) for k, v in surrogate.items()})
        if not surrogate:
            report["surrogate"] = "not scored: policies.hlc.training.surrogate_env has no " \
                                  "run_surrogate_episodes"
        # the sim-to-sim gap: what the surrogate promised and full simulation did not keep
        for b in ("5_10", "10_20") if surrogate else ():
            gap = surrogate[f"spl_surrogate_{b}"] - summary[f"spl_{b}"]
            report[f"spl_gap_{b}"] = round(gap, 3)
    return report
