"""Stage 2: the robots move in MuJoCo under the frozen committed LLC (full_env.FullSimEnv).

All robots of a FullSimEnv share one model, so the task's pool is one world, replaced (and the
simulation rebuilt) every `world_steps` HLC steps. The motion reports the LLC's GRU hidden
state, which the HLC now sees, and the LLC's reward, which the task weighs with w_l. Moving
boxes stay a stage-1 matter: here the robots meet the static worlds only.
"""

import os

import numpy as np

from policies.hlc.training.full_env import FullSimConfig, FullSimEnv
from policies.hlc.training.navigation_env import MotionStep, NavigationEnv, TaskConfig


class FullMotion:
    def __init__(self, physics_dt: float):
        # the batch steps its robots on every core this process may use
        self.config = FullSimConfig(physics_dt=physics_dt, max_boxes=0,
                                    num_threads=len(os.sched_getaffinity(0)))
        self.sim: FullSimEnv | None = None

    def new_worlds(self, env: NavigationEnv) -> None:
        self.sim = FullSimEnv(env.pool[0].world, env.num_envs, self.config)

    def reset(self, env: NavigationEnv, ids: np.ndarray) -> None:
        if self.sim is None:
            self.new_worlds(env)
        self.sim.reset(ids, np.c_[env.xy[ids], env.yaw[ids]])

    def advance(self, env: NavigationEnv, commands: np.ndarray) -> MotionStep:
        s = self.sim
        s.step(commands)
        return MotionStep(s.xy, s.yaw, s.base_velocity, s.fallen | s.collided, s.llc_hidden,
                          s.llc_reward.copy())


def full_sim_env(cfg: TaskConfig, physics_dt: float) -> NavigationEnv:
    if cfg.world_pool != 1 or cfg.max_boxes:
        raise ValueError("the full-simulation stage runs one world at a time, without boxes")
    return NavigationEnv(cfg, FullMotion(physics_dt))
