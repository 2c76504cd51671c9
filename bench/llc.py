"""`citynav bench llc`: the LLC's figures on held-out terrain seeds (student by default).

Runs the policy in the training environment (noisy student observations, domain
randomization) on a terrain generated with a seed never used in training:
- flat tracking over a command grid (v_x -1..2.5, v_y -0.6..0.6, omega_z -1..1), 10 s each;
- yaw tracking in both directions; COT and wheel contact at 1.5 m/s on flat ground (after
  the first second, as tracking), the COT that the robots' randomized wheel friction alone
  costs at the speeds they drove, the power that driving wheels push into braking ones
  there, the legs' power, and the COT of the robots under and over the middle of the
  randomized joint friction (C1). Flat-ground rollouts run up the flat column, headed so that
  they stay on it (`flat_headings`), and are followed until a robot falls or leaves flat
  ground;
- fall rate: 20 s episodes with one random command each, drawn from the full training
  distribution, on tiles of every type, levels 0-4, with the training pushes (with its
  95 % interval, the falls and episodes of each start tile's terrain type and of each band
  of commanded speed, the falls per terrain type of the tile where they happened, and per
  cause: tipped over, base on the ground, or base low; and by the speed over the second
  before: near the command, or held back below it);
- max step up / down, max slope down (and up) and max stair riser at 1 m/s: the highest tile
  level crossed by >= half of the robots (start 1.5 m from the edge; success = 2.5 m travelled
  without a fall), on success rates fitted non-increasing in the level, so that one level
  that a few robots fail does not hide the harder ones they cross; the counts per level too;
  the same for stairs at 2 m/s, with the falls per level (where a fast command meets a
  riser the robot cannot climb);
- student-teacher gap (flat tracking, student minus teacher, on the same robots) and
  inference time.
Every rollout draws its robots from its own seed, so that any two policies benched with the
same `seed` meet the same robots, commands and terrain.
"""

import time
from pathlib import Path

import numpy as np
import torch

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError
from policies.llc.observe import FALL_CAUSES
from policies.llc.policy import LLCPolicy
from policies.llc.training.env import LLCEnv
from policies.llc.training.recipe import LLCEnvConfig
from policies.llc.training.terrain import LEVELS, TILE, TYPES, level_parameter
from sim import metrics
from sim.robot import constants as rc

HELD_OUT_TERRAIN_SEED = 9001
FLAT_START_LEVEL = 2  # flat-ground rollouts start at y = 20 m, 60 m below the column's end
FLAT_COLUMN_END = TILE  # x (m): the flat column (TYPES[0]) ends, the bumpy one begins
# the fall-rate rollout: episodes of one random command each, and its section of the seed
MIXED_EPISODES, MIXED_SECONDS, MIXED_SECTION = 100, 20.0, 2
# stairs climbed at a fast command: 4 s is time to reach the top tread (2.5 m out) and
# to start down the far side, not to drive off the tile
FAST_STAIRS_SPEED, FAST_STAIRS_SECONDS, FAST_STAIRS_SECTION = 2.0, 4.0, 8
CROSSED_M = 2.5  # m travelled from the tile centre: a crossing rollout's success


def command_grid() -> np.ndarray:
    vx, vy, wz = (-1.0, 0.0, 1.0, 2.0, 2.5), (-0.6, 0.0, 0.6), (-1.0, 0.0, 1.0)
    return np.array([(a, b, c) for a in vx for b in vy for c in wz])


def bench_env(policy: LLCPolicy, n: int, seed: int) -> LLCEnv:
    """The bench's environment for `policy`: the held-out terrain, robots drawn from `seed`,
    no command resampling, at the twin's 400 Hz whatever rate the policy was trained at,
    through the policy's own gait prior."""
    return LLCEnv(LLCEnvConfig(num_envs=n, terrain_seed=HELD_OUT_TERRAIN_SEED, seed=seed,
                               resample_probability=0.0, physics_dt=rc.PHYSICS_DT,
                               gait_lateral_lift=policy.lateral_lift))


def mixed_tiles(episodes: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(types, levels) of the fall-rate rollout's start tiles: every type, levels 0-4, the
    same for every seed and policy (the first `episodes` of the n robots are scored)."""
    rng = np.random.default_rng(0)
    return (np.resize(rng.integers(0, len(TYPES), episodes), n),
            np.resize(rng.integers(0, 5, episodes), n))


def rollout(env: LLCEnv, policy: LLCPolicy, seconds: float, types, levels, commands,
            seed: list[int], yaws: np.ndarray | None = None, flat_only: bool = False,
            labeller: LLCPolicy | None = None) -> dict:
    """Run every robot once on its tile; `followed` (steps, n) marks the samples logged
    before its first fall or before it left the terrain (or, with `flat_only`, the flat
    column), so figures are taken over those only. With a `labeller` (the student's
    teacher), `label_error` (steps, n) is the mean squared difference of the policy's
    actions from the labeller's on the same states, as DAgger scores them.

    Each rollout draws its robots from its own `seed`, not from where the previous rollout
    left the generator (which depends on the policy: a robot that falls or leaves the
    terrain is reset with new draws), so that two policies meet the same robots. Figures are
    taken over the samples before a robot's end only: a robot reset at its tile would
    accelerate from rest again, or drive on onto the bumpy column.

    Only terminations are falls: the episode limit is lifted for the rollout, and a robot
    that leaves the terrain (a time-out) stops being followed without counting as a fall."""
    n, steps = env.num_envs, int(seconds / rc.LLC_DT)
    env.max_episode_length = max(env.max_episode_length, steps + 1)
    env.evaluate(types, levels, commands, seed, yaws)
    first_commands = env.commands.copy()  # drawn by `evaluate` where `commands` is None
    policy.reset()
    if labeller is not None:
        labeller.reset()
    label_error = np.zeros((steps, n))
    wheel_friction = env.actuators.c1[:, -1].copy(), env.actuators.c2[:, -1].copy()
    a = env.index.base_qpos_adr
    start = env.qpos[:, a:a + 2].copy()
    v, omega, contact = np.zeros((steps, n, 3)), np.zeros((steps, n, 3)), np.zeros((steps, n, 4))
    power, circulation, legs = np.zeros((steps, n)), np.zeros((steps, n)), np.zeros((steps, n))
    reward = np.zeros((steps, n))  # the training reward, at the env's scales
    followed = np.zeros((steps, n), dtype=bool)
    fell_at = np.full(n, steps)
    left = np.zeros(n, dtype=bool)  # left the terrain: followed no further
    travelled = np.zeros(n)
    fell_xy = np.full((n, 2), np.nan)  # where each robot was at its fall (before the reset)
    fell_causes = np.zeros((n, len(FALL_CAUSES)), dtype=bool)  # which criteria it met there
    obs = env.get_observations()
    for k in range(steps):
        before = env.qpos[:, a:a + 2].copy()
        actions = policy.act(obs[policy.group].numpy())
        if labeller is not None:
            label_error[k] = ((actions - labeller.act(obs[labeller.group].numpy())) ** 2).mean(1)
        obs, rew, done, extras = env.step(torch.as_tensor(actions, dtype=torch.float32))
        done, reward[k] = done.numpy(), rew.numpy()
        s = env._state()
        v[k], omega[k], power[k] = s["v"], s["omega"], env.positive_power
        circulation[k], legs[k] = env.wheel_circulation, env.leg_power
        contact[k] = s["wheel_contact"]
        alive = (fell_at == steps) & ~left
        left |= alive & extras["time_outs"].numpy()
        if flat_only:  # onto the bumpy column, beside the flat one (x 0..8 m)
            left |= alive & ~done & (env.qpos[:, a] >= FLAT_COLUMN_END)
        if k < steps - 1:
            newly = alive & done & ~left
            fell_at[newly] = k
            fell_xy[newly] = before[newly]
            fell_causes[newly] = np.stack([env.fall_causes[c] for c in FALL_CAUSES], 1)[newly]
            on = alive & ~newly & ~left
            travelled[on] = np.linalg.norm(env.qpos[on, a:a + 2] - start[on], axis=1)
        followed[k] = alive & ~done & ~left  # a robot done at step k was already reset
    return {"v": v, "omega": omega, "power": power, "circulation": circulation, "legs": legs,
            "reward": reward, "contact": contact, "fell_at": fell_at, "fell_xy": fell_xy,
            "fell_causes": fell_causes, "travelled": travelled,
            "steps": steps, "followed": followed, "wheel_friction": wheel_friction,
            "commands": first_commands, "label_error": label_error}


def flat_headings(commands: np.ndarray) -> np.ndarray:
    """Headings (rad) that keep flat-ground rollouts from `FLAT_START_LEVEL` on the flat column
    (x 0..8 m, y 0..80 m; the border at x < 0 is flat as well): the first velocity points
    along +y, or along -y when the robot turns clockwise, so that a straight path runs up
    the column and a circle's centre lies on the border's side, never over the bumpy column
    at x > 8 m. With random headings a quarter of the robots cruising at 1.5 m/s drove onto
    it within 3 s, and more than half were reset (off the terrain, or fallen) before 10 s."""
    vx, vy, wz = np.asarray(commands, float).T
    travel = np.where(wz < 0, -np.pi / 2, np.pi / 2)
    return travel - np.where(np.hypot(vx, vy) > 0, np.arctan2(vy, vx), 0.0)


def followed_mean(x: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """(n,) mean over time of (T, n) `x` where `keep`; NaN for a robot never kept."""
    count = keep.sum(0)
    total = np.where(keep, x, 0.0).sum(0)
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def tracking_errors(log: dict, commands: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-robot mean |v_xy - cmd| and |omega_z - cmd| after the first second (5 Hz LPF),
    over the samples followed (all of them in a log without `followed`)."""
    v = metrics.lowpass(log["v"], 1 / rc.LLC_DT)
    w = metrics.lowpass(log["omega"][..., 2], 1 / rc.LLC_DT)
    k0 = int(1.0 / rc.LLC_DT)
    keep = log.get("followed", np.ones(v.shape[:2], dtype=bool))[k0:]
    lin = followed_mean(np.linalg.norm(v[k0:, :, :2] - commands[None, :, :2], axis=2), keep)
    yaw = followed_mean(np.abs(w[k0:] - commands[None, :, 2]), keep)
    return lin, yaw


def _figure(x: float, digits: int) -> float | None:
    """A figure for the JSON: rounded, None where no sample was followed."""
    return None if np.isnan(x) else round(float(x), digits)


def _mean_figure(x: np.ndarray, where: np.ndarray, digits: int) -> float | None:
    """The figure of the mean of `x` over the samples `where`; None if there are none."""
    return _figure(x[where].mean() if where.any() else np.nan, digits)


def wheel_friction_cot(speed: np.ndarray, c1: np.ndarray, c2: np.ndarray, mass: float
                       ) -> np.ndarray:
    """The COT that the wheels' joint friction alone costs a robot rolling at `speed` (m/s)
    without slip: four wheels at omega = v / r, each dissipating (C1 omega + C2) omega, over
    m g v. `cot_flat_1p5mps` includes it: no policy drives below it."""
    omega = speed / rc.WHEEL_RADIUS
    return 4 * (c1 * omega + c2) * omega / (mass * metrics.GRAVITY * speed)


def cot_by_joint_friction(cot: np.ndarray, moving: np.ndarray, c1: np.ndarray,
                          split: float) -> tuple[float, float]:
    """The mean COT of the robots whose viscous joint friction C1 (`c1`, (n,)) lies under
    `split` and of those at or over it, over the samples `moving` ((T, n)); NaN for a half
    without samples. The teacher observes C1 and C2 and the student must infer them: the
    student's COT gap to its teacher lay in the upper half of C1."""
    low = np.asarray(c1) < split

    def mean(robots: np.ndarray) -> float:
        where = moving & robots[None]
        return float(cot[where].mean()) if where.any() else np.nan

    return mean(low), mean(~low)


def wilson_interval(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % (Wilson score) interval of a rate of k in n: with 100 episodes, 7 falls say a fall
    rate between 3 % and 14 %."""
    p, z2 = k / n, z * z
    center = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z / (1 + z2 / n) * np.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return max(0.0, center - half), min(1.0, center + half)


def falls_by_terrain(types: np.ndarray, fell: np.ndarray) -> dict[str, list[int]]:
    """[falls, episodes] per terrain type (`TYPES` indices in `types`), for the types drawn."""
    return {name: [int(fell[types == i].sum()), int((types == i).sum())]
            for i, name in enumerate(TYPES) if (types == i).any()}


def falls_by_tile_at_fall(xy: np.ndarray) -> dict[str, int]:
    """Falls per terrain type of the tile under the robot when it fell (`xy`: (k, 2) map
    positions; "border" for the flat margin around the grid). At the mixed rollout's speeds
    a robot leaves its start tile within seconds: of one student's 13 falls on seed 1, 6 were
    on a tile of another type than the start, and one on the border."""
    column = np.floor(np.asarray(xy)[:, 0] / TILE).astype(int)
    row = np.floor(np.asarray(xy)[:, 1] / TILE).astype(int)
    inside = (column >= 0) & (column < len(TYPES)) & (row >= 0) & (row < LEVELS)
    names = np.where(inside, np.array(TYPES)[np.clip(column, 0, len(TYPES) - 1)], "border")
    return {name: int((names == name).sum()) for name in (*TYPES, "border")
            if (names == name).any()}


def falls_by_cause(causes: np.ndarray) -> dict[str, int]:
    """Falls per cause (`causes`: (k, 3) flags in `FALL_CAUSES` order, one row per fall): a
    robot that tipped past 72 deg is a flip whatever else touched; one that did not but hit
    the ground with its base bottomed out; "low" is a base under 0.2 m without either."""
    causes = np.asarray(causes, dtype=bool).reshape(-1, len(FALL_CAUSES))
    contact, flipped, low = causes.T
    return {"flipped": int(flipped.sum()), "base_contact": int((contact & ~flipped).sum()),
            "low": int((low & ~contact & ~flipped).sum())}


def falls_by_command_speed(commands: np.ndarray, fell: np.ndarray) -> dict[str, list[int]]:
    """[falls, episodes] per band of commanded planar speed |(v_x, v_y)| (m/s): the mixed
    rollout draws speeds up to 2.8 m/s, above the paper's missions' 1.68 m/s mean, and the
    students' falls gather at the fast end."""
    speed = np.hypot(commands[:, 0], commands[:, 1])
    bands = {"<1": (0.0, 1.0), "1-1.5": (1.0, 1.5), "1.5-2": (1.5, 2.0), ">=2": (2.0, np.inf)}
    masks = {name: (speed >= lo) & (speed < hi) for name, (lo, hi) in bands.items()}
    return {name: [int(fell[m].sum()), int(m.sum())] for name, m in masks.items()}


HELD_BACK = 0.75  # of the commanded speed, over the last second before a fall
FALL_WINDOW_STEPS = round(1.0 / rc.LLC_DT)


def speed_before_fall(v: np.ndarray, fell_at: np.ndarray, robots: np.ndarray) -> np.ndarray:
    """Mean planar base speed (m/s) over the second before each robot's fall (`v`: (steps,
    n, 3) base-frame velocities; `fell_at`: the step of each fall; `robots`: the robots that
    fell), over the steps there are where one falls within its first second."""
    speed = np.hypot(v[:, :, 0], v[:, :, 1])
    return np.array([speed[max(0, fell_at[i] - FALL_WINDOW_STEPS):max(1, fell_at[i]), i].mean()
                     for i in robots])


def falls_by_speed_before(speed: np.ndarray, commanded: np.ndarray) -> dict[str, int]:
    """Falls of robots still near their command over the second before ("at_speed": at
    least 75 % of it) and of robots held back below it, as at a riser they could not climb:
    of one student's 10 falls on seeds 1-3, 4 came at a step edge at speed and 4 on stairs
    at 0.15-1.3 m/s against 2-2.4 commanded."""
    at_speed = np.asarray(speed) >= HELD_BACK * np.asarray(commanded)
    return {"at_speed": int(at_speed.sum()), "held_back": int((~at_speed).sum())}


def monotone_success(crossed: np.ndarray, robots: np.ndarray) -> np.ndarray:
    """Success rates per level, fitted non-increasing in the level (pool-adjacent-violators,
    weighted by the robots per level): a higher step is never easier, so a level that falls
    below its harder neighbours is the noise of a few robots and is pooled with them."""
    blocks = []  # [successes, robots, levels pooled]
    for c, r in zip(crossed.astype(float), robots.astype(float), strict=True):
        blocks.append([c, r, 1])
        while len(blocks) > 1 and blocks[-2][0] / blocks[-2][1] < blocks[-1][0] / blocks[-1][1]:
            c2, r2, k2 = blocks.pop()
            blocks[-1] = [blocks[-1][0] + c2, blocks[-1][1] + r2, blocks[-1][2] + k2]
    return np.concatenate([np.full(k, c / r) for c, r, k in blocks])


def highest_level_crossed(crossed: np.ndarray, robots: np.ndarray) -> int:
    """The highest level whose fitted success rate is at least one half; -1 if none is."""
    return int(np.flatnonzero(monotone_success(crossed, robots) >= 0.5).max(initial=-1))


def _max_crossed(env, policy, kind: str, seconds: float, per_level: int, seed: list[int],
                 speed: float = 1.0) -> tuple[float, list[int], list[int]]:
    """The hardest level of `kind` crossed at `speed` (its parameter: m or deg), and the
    robots that crossed and that fell on each level."""
    n = env.num_envs
    levels = np.resize(np.repeat(np.arange(LEVELS), per_level), n)
    types = np.full(n, TYPES.index(kind))
    log = rollout(env, policy, seconds, types, levels, np.tile([speed, 0.0, 0.0], (n, 1)), seed)
    crossed, fell = crossed_and_fell_per_level(log, levels)
    best = highest_level_crossed(crossed, np.bincount(levels, minlength=LEVELS))
    return (level_parameter(kind, best) if best >= 0 else 0.0), crossed.tolist(), fell.tolist()


def crossed_and_fell_per_level(log: dict, levels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(LEVELS,) robots of a crossing rollout that crossed (2.5 m travelled without a fall)
    and that fell, per tile level; a robot counted in neither stalled short of the distance."""
    fell = log["fell_at"] < log["steps"]
    crossed = ~fell & (log["travelled"] >= CROSSED_M)
    return (np.bincount(levels, weights=crossed, minlength=LEVELS).astype(int),
            np.bincount(levels, weights=fell, minlength=LEVELS).astype(int))


def run_llc_bench(controller: str = "llc", quick: bool = False, seed: int = 1,
                  folder: Path | None = None) -> dict:
    """The figures of the module docstring. `seed` draws the robots (payload, friction, gains,
    latency), their observation noise and the mixed-terrain commands; figures that differ
    between seeds by more than between two policies do not rank them. `folder` holds the
    checkpoints, by default the committed ones (the student's gap is to the teacher beside it)."""
    folder = folder or CHECKPOINT_DIR
    torch.set_num_threads(1)
    n = 45 if quick else 100
    policy = LLCPolicy.load(controller, n, folder)  # a missing checkpoint fails at once
    # the student's gap is to its own teacher, which acts through the same gait prior
    teacher = None if controller == "llc-teacher" else LLCPolicy.load("llc-teacher", n, folder)
    if teacher is not None and teacher.lateral_lift != policy.lateral_lift:
        raise CheckpointError(f"{folder}: the student and the teacher were trained with "
                              f"different gait priors (lateral lift {policy.lateral_lift} "
                              f"and {teacher.lateral_lift} rad): not a student and its teacher")
    env = bench_env(policy, n, seed)
    grid = command_grid()
    commands = np.resize(grid, (n, 3))
    # every flat-ground rollout runs on the flat column, headed to stay on it
    flat, flat_level = np.zeros(n, int), np.full(n, FLAT_START_LEVEL)
    seconds = 5.0 if quick else 10.0
    log = rollout(env, policy, seconds, flat, flat_level, commands, [seed, 0],
                  flat_headings(commands), flat_only=True)
    lin, yaw = tracking_errors(log, commands)
    in_grid = np.arange(n) < len(grid)
    pos, neg = in_grid & (commands[:, 2] > 0), in_grid & (commands[:, 2] < 0)
    straight = in_grid & (commands[:, 1] == 0) & (commands[:, 2] == 0)
    lateral = in_grid & (commands[:, 1] != 0)
    result = {"controller": controller, "quick": quick,
              "flat_tracking_error_mps": _figure(np.nanmean(lin[in_grid]), 3),
              # the grid's parts: v_x alone, and the two thirds of it with v_y = +-0.6
              "flat_tracking_error_straight_mps": _figure(np.nanmean(lin[straight]), 3),
              "flat_tracking_error_lateral_mps": _figure(np.nanmean(lin[lateral]), 3),
              "yaw_tracking_error_radps": _figure(np.nanmean(yaw[pos | neg]), 3),
              "yaw_tracking_error_pos_radps": _figure(np.nanmean(yaw[pos]), 3),
              "yaw_tracking_error_neg_radps": _figure(np.nanmean(yaw[neg]), 3),
              "flat_grid_falls": int((log["fell_at"][in_grid] < log["steps"]).sum()),
              # the share of the grid's samples taken (the rest: after a fall, or off flat)
              "flat_grid_followed": round(float(log["followed"][:, in_grid].mean()), 3),
              # each command of the grid: where the policy tracks and where it does not
              "flat_grid": [{"command": commands[i].tolist(),
                             "tracking_error_mps": _figure(lin[i], 3),
                             "yaw_rate_error_radps": _figure(yaw[i], 3),
                             "fell": bool(log["fell_at"][i] < log["steps"])}
                            for i in np.flatnonzero(in_grid)]}

    cruise_commands = np.tile([1.5, 0.0, 0.0], (n, 1))
    cruise = rollout(env, policy, seconds, flat, flat_level, cruise_commands, [seed, 1],
                     flat_headings(cruise_commands), flat_only=True)
    speed = np.linalg.norm(metrics.lowpass(cruise["v"], 1 / rc.LLC_DT)[..., :2], axis=2)
    # at 1.5 m/s: after the first second, as tracking (from rest the COT reads ~0.5 there)
    cruising = cruise["followed"].copy()
    cruising[:int(1.0 / rc.LLC_DT)] = False
    moving = cruising & (speed > metrics.MIN_SPEED)
    cot = cruise["power"] / (env.index.mass * metrics.GRAVITY * np.maximum(speed, 1e-9))
    result["cot_flat_1p5mps"] = _mean_figure(cot, moving, 4)
    # the share of it that the randomized wheel friction (C1, C2 of each robot) takes anyway
    c1, c2 = cruise["wheel_friction"]
    floor = wheel_friction_cot(np.maximum(speed, 1e-9), c1[None], c2[None], env.index.mass)
    result["cot_wheel_friction_floor"] = _mean_figure(floor, moving, 4)
    # ... and the COT under and over the middle of the randomized joint friction's range
    middle = float(np.mean(env.cfg.randomization.coulomb_c1))
    low, high = cot_by_joint_friction(cot, moving, c1, middle)
    result["cot_flat_1p5mps_low_joint_friction"] = _figure(low, 4)
    result["cot_flat_1p5mps_high_joint_friction"] = _figure(high, 4)
    # the wheels' fight inside it: power that driving wheels push into braking ones (W)
    result["wheel_power_circulation_w"] = _mean_figure(cruise["circulation"], moving, 1)
    result["positive_power_w"] = _mean_figure(cruise["power"], moving, 1)
    # ... and the legs' share of it, which a robot that only drives needs none of
    result["leg_power_w"] = _mean_figure(cruise["legs"], moving, 1)
    result["mean_speed_flat_1p5mps"] = _mean_figure(speed, cruising, 3)
    result["cruise_followed"] = round(float(cruise["followed"].mean()), 3)
    result["wheel_contact_ratio_flat"] = _mean_figure(cruise["contact"].mean(axis=2), cruising, 3)

    episodes = 20 if quick else MIXED_EPISODES
    mixed_types, mixed_levels = mixed_tiles(episodes, n)
    # commands from the full training distribution (the env starts its command curriculum
    # at half the ranges)
    env.command_scale = 1.0
    mixed = rollout(env, policy, 10.0 if quick else MIXED_SECONDS, mixed_types, mixed_levels,
                    None, [seed, MIXED_SECTION])
    fell = mixed["fell_at"][:episodes] < mixed["steps"]
    result["fall_rate"] = round(float(fell.mean()), 3)
    result["fall_rate_episodes"] = episodes
    result["fall_rate_ci95"] = [round(x, 3) for x in wilson_interval(int(fell.sum()), episodes)]
    result["falls_by_terrain"] = falls_by_terrain(mixed_types[:episodes], fell)
    result["falls_by_tile_at_fall"] = falls_by_tile_at_fall(mixed["fell_xy"][:episodes][fell])
    result["falls_by_command_speed"] = falls_by_command_speed(mixed["commands"][:episodes], fell)
    result["falls_by_cause"] = falls_by_cause(mixed["fell_causes"][:episodes][fell])
    fallen = np.flatnonzero(fell)
    before = speed_before_fall(mixed["v"], mixed["fell_at"], fallen)
    result["falls_by_speed_before"] = falls_by_speed_before(
        before, np.hypot(*mixed["commands"][fallen, :2].T))

    per_level = max(1, n // LEVELS)
    result["crossed_per_level"] = {"robots_per_level": per_level}
    for section, (key, kind, duration, digits) in enumerate((
            ("max_step_up_m", "step_up", 6.0, 3), ("max_step_down_m", "step_down", 6.0, 3),
            # max_slope_deg is the descent, max_slope_up_deg the climb
            ("max_slope_deg", "slope_down", 8.0, 1), ("max_slope_up_deg", "slope_up", 8.0, 1),
            ("max_stair_riser_m", "stairs_up", 8.0, 3)), start=3):
        best, crossed, _ = _max_crossed(env, policy, kind, duration, per_level, [seed, section])
        result[key] = round(best, digits)
        result["crossed_per_level"][kind] = crossed
    # commanded fast at stairs it cannot climb, a robot falls where at 1 m/s it stalls at a
    # riser: the held-back falls of the mixed rollout
    best, crossed, fell = _max_crossed(env, policy, "stairs_up", FAST_STAIRS_SECONDS, per_level,
                                       [seed, FAST_STAIRS_SECTION], speed=FAST_STAIRS_SPEED)
    result["max_stair_riser_fast_m"] = round(best, 3)
    result["stairs_fast"] = {"speed_mps": FAST_STAIRS_SPEED, "crossed_per_level": crossed,
                             "fell_per_level": fell}

    if teacher is not None:
        tlog = rollout(env, teacher, seconds, flat, flat_level, commands, [seed, 0],
                       flat_headings(commands), flat_only=True)  # the same robots
        tlin, _ = tracking_errors(tlog, commands)
        result["teacher_flat_tracking_error_mps"] = _figure(np.nanmean(tlin[in_grid]), 3)
        result["student_teacher_gap"] = _figure(
            np.nanmean(lin[in_grid]) - np.nanmean(tlin[in_grid]), 3)
    single = LLCPolicy.load(controller, 1, folder)
    obs = np.zeros((1, single.obs_dim))
    start = time.perf_counter()
    for _ in range(1000):
        single.act(obs)
    result["inference_ms"] = round((time.perf_counter() - start), 3)
    result["terrain_seed"], result["robot_seed"] = HELD_OUT_TERRAIN_SEED, seed
    return result
