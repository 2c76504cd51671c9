"""`citynav bench llc-run RUN_DIR --like CHECKPOINT`: a training run's saved checkpoints side by
side on a short flat-ground probe, to see how a stage moves and to pick a checkpoint from it.

A stage's policies differ from one saved checkpoint to the next by as much as a stage moves
them: in the twenty-eighth sitting's stage the flat tracking of checkpoints twenty iterations
apart read 0.101, 0.144, 0.116 m/s (docs/llc.md). The last checkpoint of a run is one draw of
that noise, so the probe runs every `every`-th one (rsl-rl's `model_N.pt` in the run folder,
teacher or student) through the bench's flat grid and its 1.5 m/s cruise, 6 s each, at the
twin's 400 Hz. The robots come from `seed` (11 by default): not the bench's seeds, so that a
checkpoint picked here is then measured by `bench llc` on robots it was not picked on.
`like` is an exported checkpoint of the run (its --out): it gives the architecture, the
gait prior and the reward scales of `cruise_reward_per_step`, the training reward a step of
the cruise.

PPO improves a policy with its exploration noise on, so `noise` (F) probes the policies with
their actions drawn around the mean with F times each checkpoint's own action std, as in
training at F = 1. The twenty-ninth sitting found the stages' speed drift that way: at the
twenty-fifth sitting's teacher's std, a mean that overshoots 1.5 m/s by 8 % earns more a step
of the cruise than that teacher's mean, and less without the noise (docs/llc.md).
"""

import json
import re
from pathlib import Path

import numpy as np
import torch

from bench.llc import FLAT_START_LEVEL, command_grid, flat_headings, rollout, tracking_errors
from policies.checkpoints import CheckpointError
from policies.llc.config import LLCEnvConfig, RewardScales, known_reward_scales
from policies.llc.env import LLCEnv
from policies.llc.pick import policy_weights
from policies.llc.policy import LLCPolicy
from sim import metrics
from sim.robot import constants as rc

PROBE_SECONDS = 6.0
CRUISE_COMMAND = (1.5, 0.0, 0.0)
_MODEL_FILE = re.compile(r"model_(\d+)\.pt")


def run_checkpoints(run_dir: Path, every: int = 1) -> list[tuple[int, Path]]:
    """(iteration, path) of every `every`-th model_N.pt of a run folder by iteration, the last
    one always included."""
    if every < 1:
        raise ValueError(f"every {every}: expected 1 or more")
    found = sorted((int(m.group(1)), p) for p in Path(run_dir).glob("model_*.pt")
                   if (m := _MODEL_FILE.fullmatch(p.name)))
    if not found:
        raise CheckpointError(f"{run_dir}: no model_N.pt checkpoints (not a training run folder)")
    picked = found[::every]
    return picked if picked[-1] == found[-1] else [*picked, found[-1]]


class NoisyPolicy:
    """A policy whose actions are drawn around its mean with a Gaussian of std `std` (16,),
    as PPO's rollouts draw them."""

    def __init__(self, policy: LLCPolicy, std: np.ndarray, seed: int):
        self.policy, self.std = policy, np.asarray(std, dtype=float)
        self.group, self.num_robots = policy.group, policy.num_robots
        self.rng = np.random.default_rng(seed)

    def reset(self) -> None:
        self.policy.reset()

    def act(self, obs: np.ndarray) -> np.ndarray:
        mean = self.policy.act(obs)
        return mean + self.std * self.rng.standard_normal(mean.shape)


def run_reward_scales(like: Path) -> RewardScales:
    """The reward scales a run trained with, from the metadata of its exported checkpoint."""
    meta = Path(like).with_suffix(".json")
    config = json.loads(meta.read_text()).get("config", {}) if meta.is_file() else {}
    return RewardScales(**known_reward_scales(config.get("env", {}).get("rewards", {})))


def probe_env(policy: LLCPolicy, like: Path, seed: int) -> LLCEnv:
    """The probe's robots: at the twin's physics rate, on the run's reward scales."""
    return LLCEnv(LLCEnvConfig(num_envs=policy.num_robots, seed=seed, resample_probability=0.0,
                               physics_dt=rc.PHYSICS_DT, gait_lateral_lift=policy.lateral_lift,
                               far_scan=policy.far_scan, rewards=run_reward_scales(like)))


def probe(env: LLCEnv, policy: LLCPolicy, seed: int, seconds: float = PROBE_SECONDS) -> dict:
    """Flat-grid tracking and cruise figures of one policy, as `bench llc` takes them."""
    grid = np.resize(command_grid(), (env.num_envs, 3))
    flat, level = np.zeros(env.num_envs, int), np.full(env.num_envs, FLAT_START_LEVEL)
    log = rollout(env, policy, seconds, flat, level, grid, [seed, 0],
                  flat_headings(grid), flat_only=True)
    lin, yaw = tracking_errors(log, grid)
    cruise_commands = np.tile(CRUISE_COMMAND, (env.num_envs, 1))
    cruise = rollout(env, policy, seconds, flat, level, cruise_commands, [seed, 1],
                     flat_headings(cruise_commands), flat_only=True)
    speed = np.linalg.norm(metrics.lowpass(cruise["v"], 1 / rc.LLC_DT)[..., :2], axis=2)
    keep = cruise["followed"].copy()
    keep[:int(1.0 / rc.LLC_DT)] = False
    keep &= speed > metrics.MIN_SPEED
    cot = cruise["power"] / (env.index.mass * metrics.GRAVITY * np.maximum(speed, 1e-9))

    def mean(x, digits):
        return round(float(x[keep].mean()), digits) if keep.any() else None

    turning = grid[:, 2] != 0
    return {"flat_tracking_error_mps": round(float(np.nanmean(lin)), 3),
            "yaw_tracking_error_radps": round(float(np.nanmean(yaw[turning])), 3),
            "cot_flat_1p5mps": mean(cot, 4), "mean_speed_flat_1p5mps": mean(speed, 3),
            "leg_power_w": mean(cruise["legs"], 1),
            "cruise_reward_per_step": mean(cruise["reward"], 3),
            "wheel_power_circulation_w": mean(cruise["circulation"], 1)}


def run_llc_run_bench(run_dir: Path, like: Path, every: int = 1, seed: int = 11,
                      seconds: float = PROBE_SECONDS, noise: float = 0.0) -> dict:
    torch.set_num_threads(1)
    if noise < 0:
        raise ValueError(f"noise {noise}: expected a share of the action std, 0 or more")
    checkpoints = run_checkpoints(run_dir, every)
    policy = LLCPolicy(Path(like), len(command_grid()))  # a bad `like` fails before any rollout
    env = probe_env(policy, Path(like), seed)
    rows = []
    for iteration, path in checkpoints:
        weights = policy_weights(path, policy.group)
        try:
            policy.model.load_state_dict(weights)
        except RuntimeError as err:
            raise CheckpointError(f"{path}: weights do not fit {like}: {err}") from err
        policy.reset()
        acting = (NoisyPolicy(policy, noise * weights["distribution.std_param"].numpy(), seed)
                  if noise > 0 else policy)
        rows.append({"iteration": iteration, **probe(env, acting, seed, seconds)})
    return {"run_dir": str(run_dir), "like": str(like), "seed": seed, "noise": noise,
            "probe_seconds": seconds, "checkpoints": rows}
