"""The committed HLC in full simulation (MuJoCo, the committed LLC at 400 Hz): it reaches a
goal 8 m away in a seeded open world within 20 s, as the issue asks of a shipped policy."""

import numpy as np

from policies.hlc.layout import scan_points
from policies.hlc.observation import HLCObserver
from policies.hlc.policy import HLCPolicy
from policies.hlc.training.full_env import FullSimConfig, FullSimEnv
from sim.wfc_world import GeneratedWorld, from_text

# 8 x 8 tiles of 2 m: a 12 m x 12 m open floor inside the walls
OPEN = "\n".join(["########"] + ["#......#"] * 6 + ["########"])


def test_committed_hlc_reaches_a_goal_8_m_away_within_20_s():
    rng = np.random.default_rng(7)
    world = GeneratedWorld.from_tiles(from_text(OPEN))
    yaw = rng.uniform(-np.pi, np.pi)
    start = np.array([4.0, 5.0])
    goal = start[None] + 8.0 * np.array([[np.cos(0.6), np.sin(0.6)]])  # (10.6, 9.5)
    env = FullSimEnv(world, 1, FullSimConfig(seed=7))
    env.reset(np.arange(1), np.array([[*start, yaw]]))
    observer, policy = HLCObserver(1), HLCPolicy.load()
    observer.reset([0], env.xy)
    reached_at = None
    for k in range(200):  # 20 s at 10 Hz
        xy = env.xy
        if np.linalg.norm(xy - goal) < 0.5:
            reached_at = k / 10
            break
        under = env.heights(xy[:, None])[:, 0]
        scan = env.heights(scan_points(xy, env.yaw)) - under[:, None]
        command = policy.act(observer.observe(scan, xy, env.yaw, goal, goal, env.llc_hidden))
        observer.record_action(command)
        env.step(command)
        assert not env.fallen[0]
    assert reached_at is not None, f"ended {np.linalg.norm(env.xy - goal):.2f} m from the goal"
