"""`citynav bench llc`: the LLC's figures on held-out terrain seeds (student by default).

Runs the policy in the training environment (noisy student observations, domain
randomization) on a terrain generated with a seed never used in training:
- flat tracking over a command grid (v_x -1..2.5, v_y -0.6..0.6, omega_z -1..1), 10 s each;
- yaw tracking in both directions; COT and wheel contact at 1.5 m/s on flat ground, and the
  COT that the robots' randomized wheel friction alone costs at the speeds they drove;
- fall rate: 20 s episodes with one random command each, drawn from the full training
  distribution, on tiles of every type, levels 0-4, with the training pushes (and the
  falls and episodes of each terrain type);
- max step up / down and max slope down (and up) at 1 m/s: the highest tile level crossed
  by >= half of the robots (start 1.5 m from the edge; success = 2.5 m travelled without a fall);
- student-teacher gap (flat tracking, student minus teacher) and inference time.
"""

import time

import numpy as np
import torch

from policies.llc.config import LLCEnvConfig
from policies.llc.env import LLCEnv
from policies.llc.policy import LLCPolicy
from policies.llc.terrain import LEVELS, TYPES, level_parameter
from sim import metrics
from sim.robot import constants as rc

HELD_OUT_TERRAIN_SEED = 9001


def _grid() -> np.ndarray:
    vx, vy, wz = (-1.0, 0.0, 1.0, 2.0, 2.5), (-0.6, 0.0, 0.6), (-1.0, 0.0, 1.0)
    return np.array([(a, b, c) for a in vx for b in vy for c in wz])


def rollout(env: LLCEnv, policy: LLCPolicy, seconds: float, types, levels, commands) -> dict:
    """Run every robot once on its tile; logs are cut at each robot's first fall.

    Only terminations are falls: the episode limit is lifted for the rollout, and a robot
    that leaves the terrain (a time-out) stops being followed without counting as a fall."""
    n, steps = env.num_envs, int(seconds / rc.LLC_DT)
    env.max_episode_length = max(env.max_episode_length, steps + 1)
    env.evaluate(types, levels, commands)
    policy.reset()
    a = env.index.base_qpos_adr
    start = env.qpos[:, a:a + 2].copy()
    v, omega, power, contact = (np.zeros((steps, n, 3)), np.zeros((steps, n, 3)),
                                np.zeros((steps, n)), np.zeros((steps, n, 4)))
    fell_at = np.full(n, steps)
    left = np.zeros(n, dtype=bool)  # left the terrain: followed no further
    travelled = np.zeros(n)
    obs = env.get_observations()
    for k in range(steps):
        actions = policy.act(obs[policy.group].numpy())
        obs, _, done, extras = env.step(torch.as_tensor(actions, dtype=torch.float32))
        s = env._state()
        v[k], omega[k], power[k] = s["v"], s["omega"], env.positive_power
        contact[k] = s["wheel_contact"]
        alive = (fell_at == steps) & ~left
        left |= alive & extras["time_outs"].numpy()
        if k < steps - 1:
            newly = alive & done.numpy() & ~left
            fell_at[newly] = k
            on = alive & ~newly & ~left
            travelled[on] = np.linalg.norm(env.qpos[on, a:a + 2] - start[on], axis=1)
    return {"v": v, "omega": omega, "power": power, "contact": contact, "fell_at": fell_at,
            "travelled": travelled, "steps": steps}


def _tracking(log: dict, commands: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-robot mean |v_xy - cmd| and |omega_z - cmd| after the first second (5 Hz LPF)."""
    v = metrics.lowpass(log["v"], 1 / rc.LLC_DT)
    w = metrics.lowpass(log["omega"][..., 2], 1 / rc.LLC_DT)
    k0 = int(1.0 / rc.LLC_DT)
    lin = np.linalg.norm(v[k0:, :, :2] - commands[None, :, :2], axis=2).mean(0)
    yaw = np.abs(w[k0:] - commands[None, :, 2]).mean(0)
    return lin, yaw


def wheel_friction_cot(speed: np.ndarray, c1: np.ndarray, c2: np.ndarray, mass: float
                       ) -> np.ndarray:
    """The COT that the wheels' joint friction alone costs a robot rolling at `speed` (m/s)
    without slip: four wheels at omega = v / r, each dissipating (C1 omega + C2) omega, over
    m g v. `cot_flat_1p5mps` includes it: no policy drives below it."""
    omega = speed / rc.WHEEL_RADIUS
    return 4 * (c1 * omega + c2) * omega / (mass * metrics.GRAVITY * speed)


def falls_by_terrain(types: np.ndarray, fell: np.ndarray) -> dict[str, list[int]]:
    """[falls, episodes] per terrain type (`TYPES` indices in `types`), for the types drawn."""
    return {name: [int(fell[types == i].sum()), int((types == i).sum())]
            for i, name in enumerate(TYPES) if (types == i).any()}


def _max_crossed(env, policy, kind: str, seconds: float, per_level: int) -> float:
    levels = np.repeat(np.arange(LEVELS), per_level)[: env.num_envs]
    types = np.full(len(levels), TYPES.index(kind))
    n = env.num_envs
    types = np.resize(types, n)
    levels = np.resize(levels, n)
    log = rollout(env, policy, seconds, types, levels, np.tile([1.0, 0.0, 0.0], (n, 1)))
    ok = (log["fell_at"] == log["steps"]) & (log["travelled"] >= 2.5)
    best = 0.0
    for level in range(LEVELS):
        if ok[levels == level].mean() >= 0.5:
            best = level_parameter(kind, level)
        else:
            break
    return best


def run_llc_bench(controller: str = "llc", quick: bool = False) -> dict:
    torch.set_num_threads(1)
    n = 45 if quick else 100
    # evaluated at the twin's 400 Hz, whatever rate the policy was trained at
    env = LLCEnv(LLCEnvConfig(num_envs=n, terrain_seed=HELD_OUT_TERRAIN_SEED, seed=1,
                              resample_probability=0.0, physics_dt=rc.PHYSICS_DT))
    policy = LLCPolicy.load(controller, n)
    grid = _grid()
    commands = np.resize(grid, (n, 3))
    flat = np.zeros(n, int)
    seconds = 5.0 if quick else 10.0
    log = rollout(env, policy, seconds, flat, flat, commands)
    lin, yaw = _tracking(log, commands)
    in_grid = np.arange(n) < len(grid)
    pos, neg = in_grid & (commands[:, 2] > 0), in_grid & (commands[:, 2] < 0)
    straight = in_grid & (commands[:, 1] == 0) & (commands[:, 2] == 0)
    lateral = in_grid & (commands[:, 1] != 0)
    result = {"controller": controller, "quick": quick,
              "flat_tracking_error_mps": round(float(lin[in_grid].mean()), 3),
              # the grid's parts: v_x alone, and the two thirds of it with v_y = +-0.6
              "flat_tracking_error_straight_mps": round(float(lin[straight].mean()), 3),
              "flat_tracking_error_lateral_mps": round(float(lin[lateral].mean()), 3),
              "yaw_tracking_error_radps": round(float(yaw[pos | neg].mean()), 3),
              "yaw_tracking_error_pos_radps": round(float(yaw[pos].mean()), 3),
              "yaw_tracking_error_neg_radps": round(float(yaw[neg].mean()), 3),
              "flat_grid_falls": int((log["fell_at"][in_grid] < log["steps"]).sum()),
              # each command of the grid: where the policy tracks and where it does not
              "flat_grid": [{"command": commands[i].tolist(),
                             "tracking_error_mps": round(float(lin[i]), 3),
                             "yaw_rate_error_radps": round(float(yaw[i]), 3),
                             "fell": bool(log["fell_at"][i] < log["steps"])}
                            for i in np.flatnonzero(in_grid)]}

    cruise = rollout(env, policy, seconds, flat, flat, np.tile([1.5, 0.0, 0.0], (n, 1)))
    speed = np.linalg.norm(metrics.lowpass(cruise["v"], 1 / rc.LLC_DT)[..., :2], axis=2)
    moving = speed > metrics.MIN_SPEED
    cot = cruise["power"][moving] / (env.index.mass * metrics.GRAVITY * speed[moving])
    result["cot_flat_1p5mps"] = round(float(cot.mean()), 4) if moving.any() else None
    # the share of it that the randomized wheel friction (C1, C2 of each robot) takes anyway
    wheel = env.actuators.c1[:, -1], env.actuators.c2[:, -1]
    floor = wheel_friction_cot(speed, wheel[0][None], wheel[1][None], env.index.mass)
    result["cot_wheel_friction_floor"] = (round(float(floor[moving].mean()), 4)
                                          if moving.any() else None)
    result["mean_speed_flat_1p5mps"] = round(float(speed[int(1 / rc.LLC_DT):].mean()), 3)
    result["wheel_contact_ratio_flat"] = round(float(cruise["contact"].mean()), 3)

    episodes = 20 if quick else 100
    rng = np.random.default_rng(0)
    mixed_types = np.resize(rng.integers(0, len(TYPES), episodes), n)
    mixed_levels = np.resize(rng.integers(0, 5, episodes), n)
    # commands from the full training distribution (the env starts its command curriculum
    # at half the ranges; until the fourth sitting the bench sampled those)
    env.command_scale = 1.0
    mixed = rollout(env, policy, 10.0 if quick else 20.0, mixed_types, mixed_levels, None)
    fell = mixed["fell_at"][:episodes] < mixed["steps"]
    result["fall_rate"] = round(float(fell.mean()), 3)
    result["fall_rate_episodes"] = episodes
    result["falls_by_terrain"] = falls_by_terrain(mixed_types[:episodes], fell)

    per_level = max(1, n // LEVELS)
    result["max_step_up_m"] = round(_max_crossed(env, policy, "step_up", 6.0, per_level), 3)
    result["max_step_down_m"] = round(_max_crossed(env, policy, "step_down", 6.0, per_level), 3)
    # the max_slope_deg is the descent (as since the first sitting); the climb beside it
    result["max_slope_deg"] = round(_max_crossed(env, policy, "slope_down", 8.0, per_level), 1)
    result["max_slope_up_deg"] = round(_max_crossed(env, policy, "slope_up", 8.0, per_level), 1)
    result["max_stair_riser_m"] = round(_max_crossed(env, policy, "stairs_up", 8.0, per_level),
                                        3)

    if controller != "llc-teacher":
        teacher = LLCPolicy.load("llc-teacher", n)
        tlog = rollout(env, teacher, seconds, flat, flat, commands)
        tlin, _ = _tracking(tlog, commands)
        result["teacher_flat_tracking_error_mps"] = round(float(tlin[in_grid].mean()), 3)
        result["student_teacher_gap"] = round(float(lin[in_grid].mean() - tlin[in_grid].mean()),
                                              3)
    single = LLCPolicy.load(controller, 1)
    obs = np.zeros((1, single.obs_dim))
    start = time.perf_counter()
    for _ in range(1000):
        single.act(obs)
    result["inference_ms"] = round((time.perf_counter() - start), 3)
    result["terrain_seed"] = HELD_OUT_TERRAIN_SEED
    return result
