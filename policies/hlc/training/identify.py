"""Record the committed student LLC's response to HLC-like command sequences in MuJoCo, fit
the response model (response.py) and write policies/checkpoints/llc_response.json.

    python -m policies.hlc.training.identify            # record, fit, write the file

The robots run in the LLC's training environment at the twin's 400 Hz, on fixed tiles with
pushes off (LLCEnv.evaluate, as `citynav bench llc` runs it), under scripted commands that
look like an HLC's: piecewise constant, held 0.1-2 s (whole 0.1 s HLC periods), starting
from rest, with stops, reversals and small corrections. Each class is recorded in rounds;
every round restarts every robot on its tile, and a robot stops being recorded for the rest
of its round when it falls or leaves its class's tiles.
"""

import argparse
import logging
import time
from dataclasses import asdict, dataclass

import numpy as np
import torch

from policies.hlc.layout import ACTION_BOUNDS
from policies.hlc.training.response import DT, RESPONSE_PATH, LLCResponse, llc_sha256
from policies.llc.policy import LLCPolicy
from policies.llc.training.env import LLCEnv
from policies.llc.training.recipe import LLCEnvConfig
from policies.llc.training.terrain import TILE, TYPES
from sim.robot import constants as rc

LOW, HIGH = np.array(ACTION_BOUNDS).T
HLC_PERIOD = round(rc.HLC_DT / rc.LLC_DT)  # LLC steps per HLC step
FLAT, BUMPY = TYPES.index("flat"), TYPES.index("bumpy")
STAIRS = (TYPES.index("stairs_up"), TYPES.index("stairs_down"))
ROUGH_BUMPY_LEVELS = 4  # bumpy levels 0-3: 1-5.3 cm amplitude
ROUGH_STAIRS_LEVEL = 0  # 5 cm risers; level 1's 6.7 cm is past the worlds' 6.5 cm limit
FIT_TERRAIN_SEED, HELD_OUT_TERRAIN_SEED = 0, 9001
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RecordingConfig:
    robots: int = 64
    round_s: tuple[float, float] = (10.0, 6.0)  # per class (flat, rough): robots leave
    rounds: tuple[int, int] = (3, 5)  # rough tiles (8 m) sooner than the flat column
    seed: int = 1
    terrain_seed: int = FIT_TERRAIN_SEED
    hold_s: tuple[float, float] = (0.1, 2.0)
    # the kinds of a new command: a fresh uniform draw, a stop, a reversal of the last,
    # a small correction of the last (held briefly, as an HLC's chatter)
    kind_probabilities: tuple[float, float, float, float] = (0.35, 0.15, 0.15, 0.35)
    correction_std: float = 0.15  # of each axis's range
    lateral_share: float = 0.5  # fresh draws with a v_y component
    turning_share: float = 0.7  # ... with an omega_z component
    rest_s: float = 0.5  # a round starts with zero commands for up to this long


@dataclass
class Recording:
    """One class's samples, (T, n, ...): commands written before each LLC step, and after it
    the velocity (forward, left in the horizontal heading frame, yaw rate) and map pose."""

    commands: np.ndarray
    velocity: np.ndarray
    pose: np.ndarray  # x, y, yaw
    valid: np.ndarray  # bool: recorded (not fallen, on the class's tiles)
    start: np.ndarray  # bool: a segment starts here (robot at rest, nothing pending)


class ScriptedCommands:
    """HLC-like command sequences for n robots, one command per LLC step."""

    def __init__(self, cfg: RecordingConfig, n: int, rng: np.random.Generator):
        self.cfg, self.n, self.rng = cfg, n, rng
        self.command = np.zeros((n, 3))
        self.hold = np.zeros(n, dtype=int)  # LLC steps left on the current command

    def restart(self) -> None:
        """From rest: zero commands for 0..rest_s (in HLC periods)."""
        self.command[:] = 0.0
        periods = round(self.cfg.rest_s / rc.HLC_DT)
        self.hold[:] = self.rng.integers(0, periods + 1, self.n) * HLC_PERIOD

    def next(self) -> np.ndarray:
        due = np.flatnonzero(self.hold <= 0)
        if len(due):
            self.command[due] = self._draw(self.command[due])
            self.hold[due] = self._holds(len(due))
        self.hold -= 1
        return self.command.copy()

    def _holds(self, k: int) -> np.ndarray:
        lo, hi = (round(t / rc.HLC_DT) for t in self.cfg.hold_s)
        return self.rng.integers(lo, hi + 1, k) * HLC_PERIOD

    def _draw(self, last: np.ndarray) -> np.ndarray:
        c, rng, k = self.cfg, self.rng, len(last)
        fresh = rng.uniform(LOW, HIGH, (k, 3))
        fresh[rng.random(k) >= c.lateral_share, 1] = 0.0
        fresh[rng.random(k) >= c.turning_share, 2] = 0.0
        corrected = np.clip(last + rng.normal(0, c.correction_std * (HIGH - LOW), (k, 3)),
                            LOW, HIGH)
        kind = rng.choice(4, k, p=c.kind_probabilities)
        options = np.stack([fresh, np.zeros((k, 3)), np.clip(-last, LOW, HIGH), corrected])
        return options[kind, np.arange(k)]


def make_env(cfg: RecordingConfig, policy: LLCPolicy) -> LLCEnv:
    """The LLC's training environment as the bench runs it, on one thread."""
    return LLCEnv(LLCEnvConfig(num_envs=cfg.robots, terrain_seed=cfg.terrain_seed,
                               seed=cfg.seed, resample_probability=0.0,
                               physics_dt=rc.PHYSICS_DT, gait_lateral_lift=policy.lateral_lift,
                               num_threads=1))


def class_tiles(terrain_class: int, n: int, rng: np.random.Generator
                ) -> tuple[np.ndarray, np.ndarray]:
    """(types, levels) of the start tiles: the flat column's inner levels; or half bumpy
    levels 0-3, a quarter each on the lowest stairs up and down."""
    if terrain_class == 0:
        return np.full(n, FLAT), rng.integers(1, 9, n)
    kinds = np.resize([BUMPY, BUMPY, *STAIRS], n)
    levels = np.where(kinds == BUMPY, rng.integers(0, ROUGH_BUMPY_LEVELS, n),
                      ROUGH_STAIRS_LEVEL)
    return kinds, levels


def on_class_tiles(terrain_class: int, xy: np.ndarray) -> np.ndarray:
    """(n,) bool: the base is over ground of the class (flat: the flat column and the flat
    border; rough: the recorded bumpy levels and lowest stairs)."""
    column, row = np.floor(xy[:, 0] / TILE).astype(int), np.floor(xy[:, 1] / TILE).astype(int)
    inside = (column >= 0) & (column < len(TYPES)) & (row >= 0)
    if terrain_class == 0:
        return ~inside | (column == FLAT)
    bumpy = (column == BUMPY) & (row < ROUGH_BUMPY_LEVELS)
    stairs = np.isin(column, STAIRS) & (row == ROUGH_STAIRS_LEVEL)
    return inside & (bumpy | stairs)


def record(terrain_class: int, cfg: RecordingConfig, policy: LLCPolicy | None = None
           ) -> Recording:
    """Rounds of scripted commands for `cfg.robots` robots on the class's tiles."""
    n = cfg.robots
    policy = policy or LLCPolicy.load("llc", n)
    env = make_env(cfg, policy)
    rng = np.random.default_rng([cfg.seed, terrain_class])
    script = ScriptedCommands(cfg, n, rng)
    a, d = env.index.base_qpos_adr, env.index.base_dof_adr
    parts = []
    for r in range(cfg.rounds[terrain_class]):
        steps = round(cfg.round_s[terrain_class] / rc.LLC_DT)
        types, levels = class_tiles(terrain_class, n, rng)
        env.max_episode_length = steps + 1
        # fixed zero commands: pushes off; the script overwrites them before every step
        env.evaluate(types, levels, np.zeros((n, 3)), [cfg.seed, terrain_class, r])
        policy.reset()
        script.restart()
        log = {k: np.zeros((steps, n, 3)) for k in ("commands", "velocity", "pose")}
        valid = np.zeros((steps, n), dtype=bool)
        alive = np.ones(n, dtype=bool)
        obs = env.get_observations()
        for k in range(steps):
            env.commands[:] = log["commands"][k] = script.next()
            actions = policy.act(obs[policy.group].numpy())
            obs, _, done, _ = env.step(torch.as_tensor(actions, dtype=torch.float32))
            s = env._state()
            yaw = s["yaw"]
            world_v = env.qvel[:, d:d + 2]
            c, si = np.cos(yaw), np.sin(yaw)
            yaw_rate = np.einsum("nj,nj->n", s["rot"][:, 2, :], s["omega"])  # world z
            log["velocity"][k] = np.stack([c * world_v[:, 0] + si * world_v[:, 1],
                                           -si * world_v[:, 0] + c * world_v[:, 1],
                                           yaw_rate], 1)
            log["pose"][k] = np.c_[env.qpos[:, a:a + 2], yaw]
            alive &= ~done.numpy() & on_class_tiles(terrain_class, env.qpos[:, a:a + 2])
            valid[k] = alive
        start = np.zeros((steps, n), dtype=bool)
        start[0] = True
        parts.append((log, valid, start))
    return Recording(*(np.concatenate([p[0][k] for p in parts]) for k in
                       ("commands", "velocity", "pose")),
                     np.concatenate([p[1] for p in parts]), np.concatenate([p[2] for p in parts]))


COMMAND = "python -m policies.hlc.training.identify"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=RecordingConfig.robots)
    parser.add_argument("--seed", type=int, default=RecordingConfig.seed)
    parser.add_argument("--out", default=str(RESPONSE_PATH))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    torch.set_num_threads(1)
    cfg = RecordingConfig(robots=args.robots, seed=args.seed)
    policy = LLCPolicy.load("llc", cfg.robots)
    recordings, wall = {}, {}
    for terrain_class, name in enumerate(("flat", "rough")):
        t0 = time.perf_counter()
        recordings[name] = record(terrain_class, cfg, policy)
        wall[name] = round(time.perf_counter() - t0, 1)
        log.info("%s: recorded %.0f robot-seconds in %s s", name,
                 recordings[name].valid.sum() * DT, wall[name])
    t0 = time.perf_counter()
    command = COMMAND + (f" --robots {args.robots}" if args.robots != RecordingConfig.robots
                         else "") + (f" --seed {args.seed}" if args.seed != 1 else "")
    response = LLCResponse.fit(recordings, {
        "llc_sha256": llc_sha256(), "llc_checkpoint": "policies/checkpoints/llc_student.pt",
        "command": command,
        "recording": {**asdict(cfg), "physics_dt": rc.PHYSICS_DT,
                      "robot_seconds": {k: round(float(r.valid.sum() * DT), 1)
                                        for k, r in recordings.items()},
                      "wall_clock_s": wall,
                      "rough_tiles": f"bumpy levels 0-{ROUGH_BUMPY_LEVELS - 1}, stairs_up "
                                     f"and stairs_down level {ROUGH_STAIRS_LEVEL}",
                      "flat_tiles": "flat column levels 1-8 and the flat border"}})
    response.metadata["fit_wall_clock_s"] = round(time.perf_counter() - t0, 1)
    response.save(args.out)
    log.info("fitted in %s s -> %s", response.metadata["fit_wall_clock_s"], args.out)


if __name__ == "__main__":
    main()
