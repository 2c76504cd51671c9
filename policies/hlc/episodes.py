"""Held-out navigation episodes and their score, SPL (Anderson et al. 2018).

An episode is a path of 5-20 m on a generated world's navigation graph: the robot starts at
the path's first node with a random heading and has to reach its last node. SPL weighs each
success by the shortest path length over the length driven,

    SPL = 1/N sum_i S_i l_i / max(p_i, l_i),

with l_i the graph's shortest distance (the paper's "Validation of Our Approach"). Training
worlds use seeds below HELD_OUT_SEED0, the benchmark's worlds the seeds from it on.
"""

from dataclasses import dataclass

import numpy as np

from sim.wfc_world import GeneratedWorld

HELD_OUT_SEED0 = 1_000_000
LENGTH_BINS = ((5.0, 10.0), (10.0, 20.0))  # m of l_i; the paper reports SPL per bin
BIN_NAMES = ("5_10", "10_20")
PER_WORLD = 8
PATH_TRIES = 200  # draws of sample_path per episode before a world is given up on


@dataclass(frozen=True)
class EpisodeSpec:
    world_seed: int
    start: tuple[float, float, float]  # x, y, yaw: the path's first node, a random heading
    goal: tuple[float, float]  # the path's last node
    path: np.ndarray  # (k, 2) the graph path's node positions
    geodesic_m: float  # l_i: the shortest distance on the graph
    box_seed: int  # seed of the episode's moving boxes

    @property
    def length_bin(self) -> int:
        """Index into LENGTH_BINS (-1 outside them)."""
        return length_bin(self.geodesic_m)


@dataclass(frozen=True)
class EpisodeResult:
    success: bool  # within the goal radius before the time limit, without a fall
    path_length_m: float  # p_i: horizontal distance the true base travelled
    time_s: float  # until success, fall or the time limit
    fell: bool
    collided: bool  # a robot body other than the wheels touched the world


def length_bin(geodesic_m: float) -> int:
    for k, (lo, hi) in enumerate(LENGTH_BINS):
        # the last bin holds its upper end: a path of exactly 20 m is an episode too
        if lo <= geodesic_m < hi or (k == len(LENGTH_BINS) - 1 and geodesic_m == hi):
            return k
    return -1


def world_episodes(world: GeneratedWorld, count: int) -> list[EpisodeSpec]:
    """`count` episodes on one world, alternating between the two length bins (the first in
    5-10 m); fewer where the world has no path of a bin's length (a small or cut-up world)."""
    rng = np.random.default_rng(world.seed)
    specs = []
    for k in range(count):
        lo, hi = LENGTH_BINS[k % len(LENGTH_BINS)]
        for _ in range(PATH_TRIES):
            path = world.sample_path(rng, lo, hi)
            if path is not None and length_bin(path.length) == k % len(LENGTH_BINS):
                break
        else:
            return specs
        x, y = (float(v) for v in path.points[0])
        specs.append(EpisodeSpec(
            world_seed=world.seed, start=(x, y, float(rng.uniform(-np.pi, np.pi))),
            goal=(float(path.points[-1, 0]), float(path.points[-1, 1])),
            path=np.asarray(path.points, float), geodesic_m=float(path.length),
            box_seed=int(rng.integers(2**31))))
    return specs


def held_out_episodes(count: int, per_world: int = PER_WORLD,
                      seed0: int = HELD_OUT_SEED0) -> list[EpisodeSpec]:
    """`count` episodes, `per_world` on each held-out world from seed `seed0` on (the same
    list for the same arguments)."""
    specs: list[EpisodeSpec] = []
    seed = seed0
    while len(specs) < count:
        world = GeneratedWorld.generate(seed)
        specs += world_episodes(world, min(per_world, count - len(specs)))
        seed += 1
    return specs


def spl_terms(specs: list[EpisodeSpec], results: list[EpisodeResult]) -> np.ndarray:
    """(N,) S_i l_i / max(p_i, l_i)."""
    shortest = np.array([s.geodesic_m for s in specs])
    driven = np.array([r.path_length_m for r in results])
    success = np.array([r.success for r in results], float)
    return success * shortest / np.maximum(driven, shortest)


def spl_summary(specs: list[EpisodeSpec], results: list[EpisodeResult]) -> dict:
    """SPL and success rate per length bin, and the episode count of each bin."""
    if len(specs) != len(results):
        raise ValueError(f"{len(specs)} episodes but {len(results)} results")
    terms = spl_terms(specs, results)
    bins = np.array([s.length_bin for s in specs])
    success = np.array([r.success for r in results], float)
    out: dict = {}
    for k, name in enumerate(BIN_NAMES):
        mask = bins == k
        out[f"spl_{name}"] = float(terms[mask].mean()) if mask.any() else float("nan")
        out[f"success_{name}"] = float(success[mask].mean()) if mask.any() else float("nan")
        out[f"episodes_{name}"] = int(mask.sum())
    return out
