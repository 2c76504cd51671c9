"""The HLC's training task in generated worlds (sim/wfc_world.py) with moving boxes, as an
rsl-rl-lib VecEnv. How the robot moves is a `Motion`: the LLC's identified response in stage 1
(surrogate_env.py), MuJoCo with the frozen LLC in stage 2 (full_motion.py).

Height scans are lookups in the worlds' height grids plus the boxes (the robot-centric
elevation map's view of them), relative to the ground under the robot, with noise; the
observation is filled by policies/hlc/observation.py, as on the robot.

Episodes (paper, "Using Navigation Graphs for RL"): a world from the pool, a Dijkstra path
between two random nodes, a look-ahead drawn from U[5, 20] m for anchor pursuit (in a share of
episodes the path's end is the only waypoint, as in the SPL benchmark); a robot that
has stayed at its path's end for `goal_hold_s` gets a new path from there (the episode goes
on, so no samples are spent standing at a reached goal). For evaluation, `evaluate` puts
each robot on a fixed episode instead (a world, a start, one waypoint at the goal).
"""

from dataclasses import dataclass, field
from typing import Protocol

import networkx as nx
import numpy as np
import torch
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from policies.hlc import layout as L
from policies.hlc.observation import HLCObserver
from policies.hlc.training import rewards
from policies.hlc.training.waypoints import PathTracker
from sim.moving_boxes import MovingBoxes
from sim.wfc_world import HEIGHT_RESOLUTION, TILE_SIZE, GeneratedWorld

SUCCESS_RADIUS = 0.5  # m: the benchmark's success


@dataclass
class RewardWeights:
    goal: float = 1.0
    dense: float = 0.5  # times the dense schedule's factor
    exploration: float = 0.005
    stability: float = 0.5
    termination: float = -5.0
    llc: float = 0.0  # w_l, stage 2 only


@dataclass
class TaskConfig:
    num_envs: int = 1024
    seed: int = 0
    world_pool: int = 64  # worlds the robots are spread over
    world_size: int = 10  # tiles per side
    world_refresh_steps: int = 200  # a free pool world is replaced by a new seed this often
    world_steps: int = 0  # if > 0: the whole pool is replaced after so many steps (stage 2,
    # whose robots share one MuJoCo model), every episode ending as a time-out
    episode_s: float = 20.0
    lookahead_m: tuple[float, float] = (5.0, 20.0)
    goal_only_share: float = 0.3  # episodes whose one waypoint is the path's end, as in the
    # SPL benchmark (the paper's protocol): the policy must find the way itself
    path_m: tuple[float, float] = (3.0, 30.0)
    max_boxes: int = 3
    goal_hold_s: float = 2.0
    scan_noise_m: float = 0.02
    dense_decay_steps: tuple[int, int] = (20_000_000, 60_000_000)  # env-steps where 1 -> 0
    memoryless: bool = False
    rewards: RewardWeights = field(default_factory=RewardWeights)


@dataclass
class MotionStep:
    xy: np.ndarray  # (n, 2) map frame
    yaw: np.ndarray  # (n,)
    velocity: np.ndarray  # (n, 3) forward, left, yaw rate
    failed: np.ndarray  # (n,) bool: collided or fell
    llc_hidden: np.ndarray | None = None  # (n, 256)
    llc_reward: np.ndarray | None = None  # (n,)


class Motion(Protocol):
    def reset(self, env: "NavigationEnv", ids: np.ndarray) -> None:
        """Put robots `ids` at rest at env.xy[ids], env.yaw[ids]."""

    def advance(self, env: "NavigationEnv", commands: np.ndarray) -> MotionStep:
        """0.1 s under the (n, 3) commands."""


class WorldEntry:
    """A generated world with what episodes need of it: node positions, shortest distances."""

    def __init__(self, world: GeneratedWorld):
        self.world = world
        g = world.graph
        self.nodes = np.array(sorted(g.nodes))
        self.node_xy = world.node_xy(self.nodes) if len(self.nodes) else np.zeros((0, 2))
        index = {v: k for k, v in enumerate(self.nodes)}
        self.distance = np.full((len(self.nodes),) * 2, np.inf)
        for a, lengths in nx.all_pairs_dijkstra_path_length(g, weight="length"):
            for b, d in lengths.items():
                self.distance[index[a], index[b]] = d

    def path(self, rng: np.random.Generator, start: int | None, lo: float, hi: float):
        """Node positions (k, 2) of a shortest path from node index `start` (None: random)
        to a random node at a graph distance in [lo, hi] (else the farthest it reaches); None
        if it reaches no other node."""
        d_all = self.distance
        if start is None:
            ok = ((d_all >= lo) & (d_all <= hi)).any(1)
            if not ok.any():
                ok = (np.isfinite(d_all) & (d_all > 0)).any(1)
            if not ok.any():
                return None
            start = int(rng.choice(np.flatnonzero(ok)))
        d = d_all[start]
        goals = np.flatnonzero((d >= lo) & (d <= hi))
        if not len(goals):
            reachable = np.flatnonzero(np.isfinite(d) & (d > 0))
            if not len(reachable):
                return None
            goals = reachable[np.argsort(d[reachable])[-1:]]
        nodes = nx.dijkstra_path(self.world.graph, self.nodes[start],
                                 self.nodes[int(rng.choice(goals))], weight="length")
        return self.world.node_xy(nodes)

    def nearest_node(self, xy: np.ndarray) -> int:
        return int(np.argmin(np.linalg.norm(self.node_xy - xy, axis=1)))


class NavigationEnv(VecEnv):
    def __init__(self, cfg: TaskConfig, motion: Motion, worlds: list[GeneratedWorld] | None = None):
        self.cfg = c = cfg
        n = self.num_envs = c.num_envs
        self.num_actions = L.NUM_ACTIONS
        self.max_episode_length = int(round(c.episode_s / L.HLC_DT))
        self.device = "cpu"
        self.rng = np.random.default_rng(c.seed)
        self.motion = motion
        self.next_seed = c.seed * 100_003
        self.pool = [WorldEntry(w) for w in worlds] if worlds else [
            self._new_world() for _ in range(c.world_pool)]
        self._stack_worlds()
        self.steps_in_pool = 0
        self.world_id = np.zeros(n, dtype=int)
        self.xy, self.yaw = np.zeros((n, 2)), np.zeros(n)
        self.velocity = np.zeros((n, 3))
        self.llc_hidden: np.ndarray | None = None
        self.observer = HLCObserver(n, c.memoryless)
        self.tracker = PathTracker(n)
        # one set of boxes for robots in many worlds: they move freely toward their robot
        # (over walls, which stand taller than any box, so no scan shows the difference)
        self.boxes = MovingBoxes.empty(n, c.max_boxes)
        self.held = np.zeros(n)
        self.episode_length_buf = torch.zeros(n, dtype=torch.long)
        self.env_steps = 0
        self.episode_goals = np.zeros(n)
        self.fixed = False  # evaluation: no new paths, no resets
        self.reset_ids(np.arange(n))
        self._obs = self._observe()

    # --- VecEnv contract -------------------------------------------------------------------
    def get_observations(self) -> TensorDict:
        return self._obs

    def step(self, actions: torch.Tensor):
        c, n = self.cfg, self.num_envs
        cmd = np.clip(np.asarray(actions.detach().cpu().numpy() if torch.is_tensor(actions)
                                 else actions, float), L.ACTION_LOW, L.ACTION_HIGH)
        self.observer.record_action(cmd)
        # the robots move 0.1 s, the boxes toward them
        moved = self.motion.advance(self, cmd)
        self.xy, self.yaw, self.velocity = moved.xy, moved.yaw, moved.velocity
        self.llc_hidden = moved.llc_hidden
        self.boxes.advance(self.xy, L.HLC_DT)
        failed = moved.failed
        wp1, _ = self.tracker.update(self.xy)
        # rewards see the position buffer as the observation did (before this step's visit)
        terms = self._reward_terms(wp1, _rotate(self.velocity[:, :2], self.yaw), failed,
                                   moved.llc_reward)
        reward = sum(terms.values())
        self.episode_length_buf += 1
        self.env_steps += n
        at_end = np.linalg.norm(self.xy - self.tracker.final(), axis=1) < SUCCESS_RADIUS
        self.held = np.where(at_end, self.held + L.HLC_DT, 0.0)
        time_out = self.episode_length_buf.numpy() >= self.max_episode_length
        self.steps_in_pool += 1
        if c.world_steps and self.steps_in_pool >= c.world_steps and not self.fixed:
            time_out[:] = True
            self._new_pool()
        done = failed | time_out
        log = {f"/reward/{k}": float(v.mean()) for k, v in terms.items()}
        log["/curriculum/dense_scale"] = self.dense_scale()
        if not self.fixed:
            # a robot that held its path's end long enough goes on along a new path
            reached = np.flatnonzero(self.held >= c.goal_hold_s)
            self.episode_goals[reached] += 1
            self._new_paths(reached, from_robot=True)
            ids = np.flatnonzero(done)
            if len(ids):
                log["/episode/failure"] = float(failed[ids].mean())
                log["/episode/goals"] = float(self.episode_goals[ids].mean())
                self.reset_ids(ids)
            if (self.env_steps // n) % c.world_refresh_steps == 0:
                self._refresh_world()
        self._obs = self._observe()
        extras = {"time_outs": torch.as_tensor(time_out & ~failed), "log": log}
        return (self._obs, torch.as_tensor(reward, dtype=torch.float32), torch.as_tensor(done),
                extras)

    # --- episodes --------------------------------------------------------------------------
    def reset_ids(self, ids: np.ndarray) -> None:
        if not len(ids):
            return
        rng = self.rng
        self.world_id[ids] = rng.integers(0, len(self.pool), len(ids))
        self._new_paths(ids, from_robot=False)
        self.yaw[ids] = rng.uniform(-np.pi, np.pi, len(ids))
        self._start(ids)

    def _start(self, ids: np.ndarray) -> None:
        """Robots `ids` at rest at their xy, yaw: motion, memory and boxes reset."""
        self.velocity[ids] = 0.0
        self.motion.reset(self, ids)
        self.observer.reset(ids, self.xy[ids])
        self.episode_length_buf[torch.as_tensor(ids)] = 0
        self.held[ids] = 0.0
        self.episode_goals[ids] = 0.0
        for w in np.unique(self.world_id[ids]):
            group = ids[self.world_id[ids] == w]
            fresh = MovingBoxes.sample(self.rng, self.pool[w].world, self.xy[group],
                                       self.cfg.max_boxes)
            for name in ("centers", "half_size", "height", "speed", "active"):
                getattr(self.boxes, name)[group] = getattr(fresh, name)

    def evaluate(self, worlds: list[int], starts: np.ndarray, goals: np.ndarray,
                 box_seed: int = 0) -> None:
        """Fixed episodes: robot i in pool world worlds[i] at starts[i] (x, y, yaw), one
        waypoint at goals[i]; no resets or new paths until the next call."""
        ids = np.arange(self.num_envs)
        self.rng = np.random.default_rng(box_seed)
        self.fixed = True
        self.world_id[:] = worlds
        self.xy[:], self.yaw[:] = starts[:, :2], starts[:, 2]
        for i in ids:
            self.tracker.set_paths([i], [np.stack([starts[i, :2], goals[i]])],
                                   np.array([np.inf]), starts[i:i + 1, :2])
        self._start(ids)
        self._obs = self._observe()

    def _new_paths(self, ids: np.ndarray, from_robot: bool) -> None:
        c, rng = self.cfg, self.rng
        for i in ids:
            entry = self.pool[self.world_id[i]]
            start = entry.nearest_node(self.xy[i]) if from_robot else None
            path = entry.path(rng, start, *c.path_m)
            while path is None:  # a world whose nodes have no neighbours: take another
                self.world_id[i] = rng.integers(0, len(self.pool))
                entry = self.pool[self.world_id[i]]
                path = entry.path(rng, None, *c.path_m)
            if from_robot:
                path = np.concatenate([self.xy[i][None], path])
            else:
                self.xy[i] = path[0] + rng.uniform(-0.3, 0.3, 2)
            if rng.random() < c.goal_only_share:
                path = np.stack([self.xy[i], path[-1]])
            self.tracker.set_paths([i], [path], rng.uniform(*c.lookahead_m), self.xy[i][None])
        self.held[ids] = 0.0

    # --- worlds ----------------------------------------------------------------------------
    def _new_world(self) -> WorldEntry:
        self.next_seed += 1
        return WorldEntry(GeneratedWorld.generate(self.next_seed, self.cfg.world_size))

    def _new_pool(self) -> None:
        """Every pool world replaced by a new seed (the motion rebuilds its simulation)."""
        self.pool = [self._new_world() for _ in self.pool]
        self._stack_worlds()
        self.steps_in_pool = 0
        if hasattr(self.motion, "new_worlds"):
            self.motion.new_worlds(self)

    def _refresh_world(self) -> None:
        """Replace a pool world no robot is in by a new seed."""
        free = np.flatnonzero(np.bincount(self.world_id, minlength=len(self.pool)) == 0)
        if len(free):
            self.pool[int(free[0])] = self._new_world()
            self._stack_worlds()

    def _stack_worlds(self) -> None:
        shapes = {e.world.heights.shape for e in self.pool}
        if len(shapes) != 1:
            raise ValueError(f"pool worlds differ in size: {shapes}")
        self.heights = np.stack([e.world.heights for e in self.pool]).astype(np.float32)
        self.origins = np.stack([e.world.origin for e in self.pool])
        self.stairs = np.stack([np.char.startswith(np.asarray(e.world.names)[e.world.tiles],
                                                   "stairs") for e in self.pool])

    def static_heights(self, xy: np.ndarray, w: np.ndarray | None = None) -> np.ndarray:
        """Nearest-sample static heights of (n, m, 2) points, robot i's in its world."""
        w = self.world_id if w is None else w
        g = (xy - self.origins[w][:, None]) / HEIGHT_RESOLUTION
        nx_, ny_ = self.heights.shape[1:]
        i = np.clip(g[..., 0].astype(int), 0, nx_ - 1)
        j = np.clip(g[..., 1].astype(int), 0, ny_ - 1)
        return self.heights[w[:, None], i, j]

    def heights_at(self, xy: np.ndarray) -> np.ndarray:
        """(n, m, 2) map points -> (n, m) heights, moving boxes included."""
        return np.maximum(self.static_heights(xy), box_tops(self.boxes, xy))

    def ground(self, xy: np.ndarray | None = None) -> np.ndarray:
        xy = self.xy if xy is None else xy
        return self.static_heights(xy[:, None])[:, 0]

    def on_stairs(self, xy: np.ndarray | None = None) -> np.ndarray:
        xy = self.xy if xy is None else xy
        n_tiles = self.stairs.shape[1]
        tile = np.clip(np.floor(xy / TILE_SIZE).astype(int), 0, n_tiles - 1)
        return self.stairs[self.world_id, tile[:, 0], tile[:, 1]]

    # --- observations, rewards -------------------------------------------------------------
    def _observe(self, wp1=None, wp2=None) -> TensorDict:
        if wp1 is None:
            wp1, wp2 = self.tracker.update(self.xy)
        scan = self.heights_at(L.scan_points(self.xy, self.yaw)) - self.ground()[:, None]
        scan += self.rng.normal(0.0, self.cfg.scan_noise_m, scan.shape)
        return self.observer.observe(scan, self.xy, self.yaw, wp1, wp2, self.llc_hidden,
                                     privileged=self.velocity)

    def dense_scale(self) -> float:
        a, b = self.cfg.dense_decay_steps
        return float(np.clip((b - self.env_steps) / max(b - a, 1), 0.0, 1.0))

    def _reward_terms(self, wp1, world_v, failed, llc_reward) -> dict:
        w, m = self.cfg.rewards, self.observer.memory
        terms = {
            "goal": w.goal * rewards.goal(self.xy, wp1),
            "dense": w.dense * self.dense_scale() * rewards.dense(self.xy, wp1, world_v),
            "exploration": w.exploration * rewards.exploration(self.xy, wp1, m.xy, m.visits,
                                                               m.valid),
            "stability": w.stability * rewards.stability(self.xy, wp1, world_v),
            "termination": w.termination * rewards.termination(failed),
        }
        if llc_reward is not None and w.llc:
            terms["llc"] = w.llc * llc_reward
        return terms

    def curriculum_state(self) -> dict:
        """What a resumed run needs: the env-steps that drive the dense reward's decay, and
        where the world seeds go on."""
        return {"env_steps": self.env_steps, "next_seed": self.next_seed}

    def load_curriculum_state(self, state: dict) -> None:
        self.env_steps = int(state["env_steps"])
        self.next_seed = int(state.get("next_seed", self.next_seed))


def box_tops(boxes: MovingBoxes, xy: np.ndarray) -> np.ndarray:
    """MovingBoxes.tops, one box slot at a time and only for robots with boxes (the scans of
    a thousand robots are 650 000 points)."""
    top = np.zeros(xy.shape[:2], dtype=np.float32)
    for k in range(boxes.active.shape[1]):
        rows = np.flatnonzero(boxes.active[:, k])
        if not len(rows):
            continue
        d = np.abs(xy[rows] - boxes.centers[rows, k][:, None])
        inside = (d <= boxes.half_size[rows, k][:, None, None]).all(axis=-1)
        top[rows] = np.maximum(top[rows], np.where(inside, boxes.height[rows, k][:, None], 0.0))
    return top


def _rotate(v: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1]], axis=1)


def to_map(offsets: np.ndarray, xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(m, 2) base-frame offsets of n robots -> (n, m, 2) map points."""
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    return np.stack([xy[:, :1] + c * offsets[None, :, 0] - s * offsets[None, :, 1],
                     xy[:, 1:] + s * offsets[None, :, 0] + c * offsets[None, :, 1]], axis=-1)
