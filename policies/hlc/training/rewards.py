"""The HLC's reward terms (paper, Supplementary "High-level Policy Rewards"), one small function
each, vectorized over n robots; the environments log every term under its name.

The robot is "at" WP1 within GOAL_RADIUS (0.75 m). The full-simulation stage adds the LLC's own
rewards (w_l x r_l, full_env.py); the surrogate has no LLC to reward, and stands in for the
LLC's reward for not terminating with `termination`.
"""

import numpy as np

GOAL_RADIUS = 0.75  # m
DENSE_SPEED = 0.5  # m/s: v_thres of the dense reward
EXPLORATION_RADIUS = 1.0  # m: buffer entries this close to the robot cost their visits


def at_waypoint(xy: np.ndarray, wp1: np.ndarray) -> np.ndarray:
    return np.linalg.norm(wp1 - xy, axis=-1) < GOAL_RADIUS


def goal(xy: np.ndarray, wp1: np.ndarray) -> np.ndarray:
    """Sparse: 1 while the robot is within 0.75 m of WP1."""
    return at_waypoint(xy, wp1).astype(float)


def dense(xy: np.ndarray, wp1: np.ndarray, velocity: np.ndarray) -> np.ndarray:
    """1 at WP1, else the speed toward WP1 clipped to [0, v_thres], over v_thres."""
    e = wp1 - xy
    d = np.linalg.norm(e, axis=-1)
    toward = np.sum(velocity * e, axis=-1) / np.maximum(d, 1e-9)
    return np.where(d < GOAL_RADIUS, 1.0, np.clip(toward, 0.0, DENSE_SPEED) / DENSE_SPEED)


def exploration(xy: np.ndarray, wp1: np.ndarray, buffer_xy: np.ndarray, visits: np.ndarray,
                valid: np.ndarray) -> np.ndarray:
    """Minus the visits of the buffer entries within 1 m of the robot, unless it is at WP1."""
    near = valid & (np.linalg.norm(buffer_xy - xy[:, None], axis=-1) < EXPLORATION_RADIUS)
    cost = -np.sum(np.where(near, visits, 0.0), axis=-1)
    return np.where(at_waypoint(xy, wp1), 0.0, cost)


def stability(xy: np.ndarray, wp1: np.ndarray, velocity: np.ndarray) -> np.ndarray:
    """exp(-2 |v|^2) at WP1: stay still at the goal."""
    speed_sq = np.sum(velocity**2, axis=-1)
    return np.where(at_waypoint(xy, wp1), np.exp(-2.0 * speed_sq), 0.0)


def termination(failed: np.ndarray) -> np.ndarray:
    """1 on the step a robot collides or falls (weighted negative)."""
    return failed.astype(float)
