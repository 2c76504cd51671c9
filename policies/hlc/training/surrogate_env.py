"""Stage 1: the robot moves by the LLC's identified response (response.py) instead of MuJoCo.

Thousands of robots step on one core: the body velocity follows the commands with the LLC's
fitted delay, lag, acceleration and braking limits and saturation (stairs are the "rough"
class), the pose integrates it exactly, and a robot fails where the LLC does: its footprint
over a rise above the LLC's measured step-up (a wall, a box, a level's edge) or a drop beyond
its step-down (llc_student.json capabilities).
"""

import numpy as np

from policies.hlc.training.navigation_env import MotionStep, NavigationEnv, TaskConfig, to_map
from policies.hlc.training.response import LLCResponse, integrate_pose
from policies.llc.policy import capabilities

LLC_STEPS = 5  # per HLC step (50 Hz / 10 Hz)
# the robot's outline (wheels included) sampled in the base frame, m
FOOTPRINT = np.stack(np.meshgrid([-0.45, -0.225, 0.0, 0.225, 0.45], [-0.35, 0.0, 0.35],
                                 indexing="ij"), axis=-1).reshape(-1, 2)


class SurrogateMotion:
    def __init__(self, num_robots: int, response: LLCResponse | None = None):
        self.response = LLCResponse.load(num_robots=num_robots) if response is None else \
            LLCResponse(response.params, num_robots, response.metadata)
        limits = capabilities()
        self.max_up, self.max_down = limits["max_step_up_m"], limits["max_step_down_m"]

    def reset(self, env: NavigationEnv, ids: np.ndarray) -> None:
        self.response.reset(ids)

    def advance(self, env: NavigationEnv, commands: np.ndarray) -> MotionStep:
        pose = np.c_[env.xy, env.yaw]
        rough = env.on_stairs().astype(int)
        for _ in range(LLC_STEPS):
            velocity = self.response.step(commands, rough)
            pose = integrate_pose(pose, velocity, 0.1 / LLC_STEPS)
        xy, yaw = pose[:, :2], pose[:, 2]
        rel = env.heights_at(to_map(FOOTPRINT, xy, yaw)) - env.ground(xy)[:, None]
        failed = (rel > self.max_up).any(1) | (rel < -self.max_down).any(1)
        return MotionStep(xy, yaw, velocity.copy(), failed)


def surrogate_env(cfg: TaskConfig, worlds=None) -> NavigationEnv:
    return NavigationEnv(cfg, SurrogateMotion(cfg.num_envs), worlds)


def run_surrogate_episodes(policy, specs, memoryless: bool = False, time_limit_s: float = 60.0,
                           max_boxes: int = 3, goal_radius: float = 0.5) -> list:
    """The SPL benchmark's episodes (policies/hlc/episodes.py) in the surrogate, all at once:
    each robot in its spec's world at its start, one waypoint at its goal; an episode ends at
    the goal, at a failure or at the time limit (the moving boxes are drawn alike, not the
    same ones)."""
    from policies.hlc.episodes import EpisodeResult
    from sim.wfc_world import GeneratedWorld

    seeds = sorted({s.world_seed for s in specs})
    worlds = [GeneratedWorld.generate(seed) for seed in seeds]
    n = len(specs)
    cfg = TaskConfig(num_envs=n, world_pool=len(worlds), max_boxes=max_boxes,
                     scan_noise_m=0.0, memoryless=memoryless)
    env = NavigationEnv(cfg, SurrogateMotion(n), worlds)
    starts = np.array([s.start for s in specs], float)
    goals = np.array([s.goal for s in specs], float)
    env.evaluate([seeds.index(s.world_seed) for s in specs], starts, goals,
                 specs[0].box_seed if specs else 0)
    active, success = np.ones(n, bool), np.zeros(n, bool)
    failed, length, time_s = np.zeros(n, bool), np.zeros(n), np.full(n, time_limit_s)
    for k in range(int(round(time_limit_s / 0.1))):
        before = env.xy.copy()
        _, _, done, _ = env.step(policy.act(env.get_observations()))
        length += np.where(active, np.hypot(*(env.xy - before).T), 0.0)
        done = done.numpy() & active
        reached = active & ~done & (np.linalg.norm(env.xy - goals, axis=1) < goal_radius)
        failed |= done
        success |= reached
        time_s = np.where(active & (done | reached), (k + 1) * 0.1, time_s)
        active &= ~(done | reached)
        if not active.any():
            break
    return [EpisodeResult(success=bool(success[i]), path_length_m=float(length[i]),
                          time_s=float(time_s[i]), fell=bool(failed[i]), collided=False)
            for i in range(n)]
