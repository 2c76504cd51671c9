"""`citynav bench surrogate`: how far the surrogate's identified LLC response drifts from
MuJoCo + the committed student LLC under the same commands.

Held-out command sequences (another robot seed and the held-out terrain seed than the fit's,
otherwise identify.py's recipe: piecewise constant, 0.1-2 s holds, steps from rest, stops,
reversals) run in MuJoCo on each terrain class. From every recorded state (every 0.5 s of a
round), the fitted response (policies/checkpoints/llc_response.json) is integrated open loop
under the commands that followed, as the surrogate environment steps it (velocity, then the
pose by integrate_pose), and compared with the recorded pose after 1, 2 and 3 s: position
error (m) and heading error (rad), mean and 90th percentile per class. `ideal_*` is the same
for a robot that tracks every command at once, the model's baseline.
"""

import time

import numpy as np
import torch

from policies.hlc.training.identify import (
    HELD_OUT_TERRAIN_SEED,
    Recording,
    RecordingConfig,
    record,
)
from policies.hlc.training.response import CLASSES, LLCResponse, integrate_pose
from policies.llc.policy import LLCPolicy
from sim.robot import constants as rc

HELD_OUT_SEED = 2  # identify.py fits on robot seed 1
HORIZONS_S = (1.0, 2.0, 3.0)
WINDOW_EVERY_S = 0.5


def windows(rec: Recording, horizon_steps: int, every: int) -> tuple[np.ndarray, np.ndarray]:
    """(robot, k0) of the open-loop windows: the state after step k0 - 1 and the steps
    k0 .. k0 + horizon - 1 all recorded, inside one round."""
    T, n = rec.valid.shape
    round_id = np.cumsum(rec.start[:, 0])
    robots, starts = [], []
    for k0 in range(1, T - horizon_steps + 1, every):
        span = slice(k0 - 1, k0 + horizon_steps)
        same_round = round_id[k0 - 1] == round_id[k0 + horizon_steps - 1]
        ok = rec.valid[span].all(0) & same_round
        robots.extend(np.flatnonzero(ok))
        starts.extend([k0] * int(ok.sum()))
    return np.array(robots, dtype=int), np.array(starts, dtype=int)


def open_loop(response: LLCResponse, rec: Recording, terrain_class: int, robots: np.ndarray,
              starts: np.ndarray, steps: int, ideal: bool = False) -> np.ndarray:
    """(steps, W, 3) poses of W windows integrated from the recorded state; `ideal`: the
    velocity is the command itself."""
    W, depth = len(robots), response.state.queue.shape[1]
    round_start = np.maximum.accumulate(np.where(rec.start[:, 0], np.arange(len(rec.start)), 0))
    # the commands of the calls before k0, zero before the round began
    lags = starts[:, None] - 1 - np.arange(depth)[None]
    past = rec.commands[np.maximum(lags, 0), robots[:, None]]
    past[lags < round_start[starts][:, None]] = 0.0
    response.reset(np.arange(W), rec.velocity[starts - 1, robots], past)
    pose = rec.pose[starts - 1, robots].copy()
    cls = np.full(W, terrain_class)
    out = np.empty((steps, W, 3))
    for j in range(steps):
        command = rec.commands[starts + j, robots]
        v = command if ideal else response.step(command, cls)
        pose = integrate_pose(pose, v, rc.LLC_DT)
        out[j] = pose
    return out


def errors(predicted: np.ndarray, rec: Recording, robots: np.ndarray, starts: np.ndarray,
           at: int) -> tuple[np.ndarray, np.ndarray]:
    """Position (m) and |heading| (rad) errors of the windows `at` steps after their start."""
    truth = rec.pose[starts + at - 1, robots]
    pos = np.linalg.norm(predicted[at - 1, :, :2] - truth[:, :2], axis=1)
    heading = np.abs(np.angle(np.exp(1j * (predicted[at - 1, :, 2] - truth[:, 2]))))
    return pos, heading


def run_surrogate_bench(quick: bool = False, seed: int = HELD_OUT_SEED) -> dict:
    torch.set_num_threads(1)
    response_file = LLCResponse.load()  # a response for another LLC fails at once
    cfg = RecordingConfig(robots=32 if quick else 64, seed=seed,
                          terrain_seed=HELD_OUT_TERRAIN_SEED,
                          rounds=(1, 2) if quick else (2, 3))
    policy = LLCPolicy.load("llc", cfg.robots)
    horizon = round(HORIZONS_S[-1] / rc.LLC_DT)
    result: dict = {"quick": quick, "robot_seed": seed, "terrain_seed": cfg.terrain_seed}
    t0 = time.perf_counter()
    for c, name in enumerate(CLASSES):
        rec = record(c, cfg, policy)
        robots, starts = windows(rec, horizon, round(WINDOW_EVERY_S / rc.LLC_DT))
        result[f"windows_{name}"] = len(robots)
        if not len(robots):
            continue
        response = LLCResponse(response_file.params, len(robots))
        model = open_loop(response, rec, c, robots, starts, horizon)
        ideal = open_loop(response, rec, c, robots, starts, horizon, ideal=True)
        for seconds in HORIZONS_S:
            at = round(seconds / rc.LLC_DT)
            pos, heading = errors(model, rec, robots, starts, at)
            tag = f"{seconds:g}s_{name}"
            result[f"pos_err_{tag}"] = round(float(pos.mean()), 3)
            result[f"pos_err_{tag}_p90"] = round(float(np.quantile(pos, 0.9)), 3)
            result[f"heading_err_{tag}"] = round(float(heading.mean()), 3)
            result[f"heading_err_{tag}_p90"] = round(float(np.quantile(heading, 0.9)), 3)
            ideal_pos, ideal_heading = errors(ideal, rec, robots, starts, at)
            result[f"ideal_pos_err_{tag}"] = round(float(ideal_pos.mean()), 3)
            result[f"ideal_heading_err_{tag}"] = round(float(ideal_heading.mean()), 3)
    result["wall_clock_s"] = round(time.perf_counter() - t0, 1)
    result["llc_sha256"] = response_file.metadata["llc_sha256"]
    return result
