"""`citynav bench llc-labels`: what a policy does in the flat cruise and what a labeller says.

`bench llc`'s cruise rollout (1.5 m/s on the flat column, the same robots for a seed) with
one policy acting and another labelling every state it meets, as DAgger labels a student's
rollouts: per action, the actor's mean and the label's mean after the first second. A student
that cruises off its teacher's speed does so either by not following the labels (the means
differ) or on states where the labels themselves drive so (they agree, and differ from the
teacher's own cruise: act with the teacher to read that). The forty-second sitting read the
second (docs/llc.md): the students' front hips sit 0.07-0.23 rad off the teacher's own, and
there the teacher's labels drive as the student does.
"""

from pathlib import Path

import numpy as np
import torch

from bench.llc import FLAT_START_LEVEL, bench_env, flat_headings, rollout
from policies.llc.policy import LLCPolicy
from sim import metrics
from sim.robot import constants as rc

CRUISE_COMMAND = (1.5, 0.0, 0.0)
CRUISE_SECONDS = 10.0


class RecordingPolicy:
    """A policy whose every batch of actions is kept (`actions`, one (n, 16) array a step)."""

    def __init__(self, policy: LLCPolicy):
        self.policy, self.actions = policy, []
        self.group = policy.group

    def reset(self) -> None:
        self.policy.reset()

    def act(self, obs: np.ndarray) -> np.ndarray:
        actions = self.policy.act(obs)
        self.actions.append(actions)
        return actions


def action_means(actor: np.ndarray, labels: np.ndarray, keep: np.ndarray) -> dict:
    """Per action name: the actor's and the labels' means and their mean squared difference
    over the samples `keep` ((steps, n) of (steps, n, 16) actions)."""
    a, b = actor[keep], labels[keep]
    return {name: {"actor": round(float(a[:, i].mean()), 4),
                   "label": round(float(b[:, i].mean()), 4),
                   "mse": round(float(((a[:, i] - b[:, i]) ** 2).mean()), 5)}
            for i, name in enumerate(rc.ALL_JOINTS)}


def run_llc_labels_bench(actor_path: Path, labeller_path: Path, seed: int = 1) -> dict:
    torch.set_num_threads(1)
    n = 100
    actor = RecordingPolicy(LLCPolicy(actor_path, n))
    labeller = RecordingPolicy(LLCPolicy(labeller_path, n))
    env = bench_env(actor.policy, n, seed)
    commands = np.tile(CRUISE_COMMAND, (n, 1))
    # bench llc's cruise: its rollout section 1, so that the robots are the same
    log = rollout(env, actor, CRUISE_SECONDS, np.zeros(n, int), np.full(n, FLAT_START_LEVEL),
                  commands, [seed, 1], flat_headings(commands), flat_only=True,
                  labeller=labeller)
    keep = log["followed"].copy()
    keep[:int(1.0 / rc.LLC_DT)] = False
    speed = np.linalg.norm(metrics.lowpass(log["v"], 1 / rc.LLC_DT)[..., :2], axis=2)
    a, b = np.array(actor.actions), np.array(labeller.actions)
    # the COT as bench llc takes it, over the samples kept at a speed
    moving = keep & (speed > metrics.MIN_SPEED)
    cot = log["power"] / (env.index.mass * metrics.GRAVITY * np.maximum(speed, 1e-9))
    return {"actor": str(actor_path), "labeller": str(labeller_path), "seed": seed,
            "mean_speed_flat_1p5mps": round(float(speed[keep].mean()), 3),
            "cot_flat_1p5mps": round(float(cot[moving].mean()), 4),
            "leg_power_w": round(float(log["legs"][moving].mean()), 1),
            "wheel_power_circulation_w": round(float(log["circulation"][moving].mean()), 1),
            "label_error": round(float(((a - b) ** 2)[keep].mean()), 5),
            "actions": action_means(a, b, keep)}
