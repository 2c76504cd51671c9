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
