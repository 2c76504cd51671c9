"""Full simulation for the HLC: n robots in MuJoCo, each driven by the frozen committed LLC.

The n robots are n copies of one generated world (sim/wfc_world.py) with its moving boxes
(sim/moving_boxes.py, mocap bodies, each robot its own), stepped together on a
`mujoco.batch.Batch`. Every 50 Hz tick the student LLC (one batched GRU call for all robots)
sees exactly the observations it trained on (policies/llc/training/stepping.py: the actuator
model, IMU, encoder and height-scan noise of the recipe); its height scan reads the world's
height grid and the tops of the moving boxes. One `step` is one HLC step: 0.1 s, five ticks.

Physics at the twin's 400 Hz by default (the benchmark); 200 Hz, the rate the LLC trained at,
halves the cost for training. The robots are the nominal robot (no domain randomization).
"""

from dataclasses import dataclass

import mujoco
import mujoco.batch
import numpy as np
import torch

from policies.llc import layout, observe
from policies.llc.policy import LLCPolicy
from policies.llc.training.env import build_training_model
from policies.llc.training.recipe import LLCEnvConfig
from policies.llc.training.stepping import LLCStepping, knee_limits, weighted_terms
from sim.actuators import NUM_LEG, ActuatorModel
from sim.moving_boxes import (
    MOVING_BOX_NAMES,
    MovingBoxes,
    add_moving_boxes,
    geom_sizes,
    mocap_positions,
)
from sim.robot import constants as rc
from sim.wfc_world import FLOOR0, FLOOR1, OBSTACLE, TILE_SIZE, GeneratedWorld
from sim.world import standing_qpos

TICKS_PER_STEP = round(rc.HLC_DT / rc.LLC_DT)  # 5
ROLLABLE_TILES = (FLOOR0, FLOOR1, OBSTACLE)  # flat floors: the LLC's "flat" ground
SPAWN_CLEARANCE = 0.03  # m above the standing height, as the LLC's training resets
# A wheel contact whose normal lies within 15 deg of horizontal is a wheel pushing on a wall
# or a box side; a wheel climbing a stair meets the riser's edge at ~57 deg from vertical
# (a 6.4 cm riser, a 14 cm wheel), on the ground at 0 deg.
WALL_NORMAL_Z = float(np.cos(np.radians(75.0)))
_WORLD, _BODY, _WHEEL = 0, 1, 2  # what a geom is, for the collision check
BOX_ROWS = ("centers", "half_size", "height", "speed", "active")  # MovingBoxes, per robot


@dataclass(frozen=True)
class FullSimConfig:
    physics_dt: float = rc.PHYSICS_DT  # 0.005 (200 Hz) is what the LLC trained at
    max_boxes: int = 0  # moving boxes per robot: a random count 0..max_boxes each episode
    seed: int = 0  # sensor noise, gait phases, moving boxes without a seed of their own
    num_threads: int = 1  # physics threads of the batch
    controller: str = "llc"  # the committed student (policies/llc/policy.py CONTROLLERS)
    llc_env: LLCEnvConfig = LLCEnvConfig()  # the recipe: sensor noise and reward weights


@dataclass
class _WorldWithBoxes:
    """The world's geometry plus the moving boxes' mocap bodies, for build_training_model."""

    world: GeneratedWorld
    max_boxes: int

    def add_to_spec(self, spec: mujoco.MjSpec) -> None:
        self.world.add_to_spec(spec)
        if self.max_boxes:
            add_moving_boxes(spec, self.max_boxes)


class FullSimEnv(LLCStepping):
    """n robots in one generated world, each under the committed LLC; 10 Hz steps."""

    def __init__(self, world: GeneratedWorld, num_robots: int,
                 config: FullSimConfig | None = None, policy: LLCPolicy | None = None):
        self.cfg = c = config or FullSimConfig()
        self.world, self.num_envs = world, num_robots
        n = num_robots
        self.rng = np.random.default_rng(c.seed)
        self.model = build_training_model(_WorldWithBoxes(world, c.max_boxes), c.physics_dt)
        self.substeps = round(rc.LLC_DT / c.physics_dt)
        self.rl = observe.RobotLayout.from_model(self.model)
        self.index = self.rl.index
        self.batch = mujoco.batch.Batch(self.model, n, nthread=c.num_threads, persistent=True)
        b = self.batch
        self.qpos, self.qvel = b.bind("qpos"), b.bind("qvel")
        self.ctrl, self.qfrc_applied = b.bind("ctrl"), b.bind("qfrc_applied")
        self.cfrc_ext, self.xpos = b.bind("cfrc_ext"), b.bind("xpos")
        self.policy = policy or LLCPolicy.load(c.controller, n)
        robot = np.flatnonzero(self.model.body_rootid == self.index.base_body)
        self.geom_kind = np.where(np.isin(self.model.geom_bodyid, robot), _BODY, _WORLD)
        self.geom_kind[[self.model.geom(g).id for g in rc.WHEEL_GEOMS]] = _WHEEL
        self._contacts: mujoco.MjData | None = None  # scratch copy of one robot's data
        self.actuators = ActuatorModel(n)
        self.latency = np.zeros(n, dtype=int)  # the nominal robot: no command latency
        self.knee_columns, self.knee_threshold = knee_limits(c.llc_env.knee_threshold)
        self.commands = np.zeros((n, 3))
        self.phase = np.zeros(n)
        self.actions = np.zeros((n, layout.NUM_ACTIONS))
        self.leg_targets = np.tile(rc.DEFAULT_LEG_POSITIONS, (n, 1))
        self.leg_targets_1 = self.leg_targets.copy()
        self.leg_targets_2 = self.leg_targets.copy()
        self.wheel_targets = np.zeros((n, 4))
        self.qd_legs_prev = np.zeros((n, NUM_LEG))
        self.height_offset = np.zeros(n)
        self.positive_power = np.zeros(n)
        self.wheel_circulation = np.zeros(n)
        self.leg_power = np.zeros(n)
        self.boxes = MovingBoxes.empty(n, c.max_boxes)
        if c.max_boxes:
            self.mocap_pos = b.bind("mocap_pos")
            self.mocap_ids = np.array([self.model.body(name).mocapid[0]
                                       for name in MOVING_BOX_NAMES[:c.max_boxes]])
            self.box_geoms = np.array([self.model.geom(f"{name}_geom").id
                                       for name in MOVING_BOX_NAMES[:c.max_boxes]])
            self.geom_size = b.expand("geom_size")
            self.geom_rbound = b.expand("geom_rbound")
            self.geom_aabb = b.expand("geom_aabb")
        # what a step reports, per robot
        self.fallen = np.zeros(n, bool)  # fell during the last step
        # a body other than a wheel touched the world, or a wheel pushed on a wall or box side
        self.collided = np.zeros(n, bool)
        self.llc_reward = np.zeros(n)  # the LLC's weighted reward, mean over the ticks
        self.state: dict = {}
        # every robot stands somewhere walkable until its first episode's reset
        nodes = sorted(world.graph.nodes)
        first = world.node_xy(nodes[:1])[0] if nodes else np.full(2, TILE_SIZE / 2)
        self.reset(np.arange(n), np.tile([*first, 0.0], (n, 1)))

    # --- what the HLC side reads ---------------------------------------------------------
    @property
    def xy(self) -> np.ndarray:
        a = self.index.base_qpos_adr
        return self.qpos[:, a:a + 2].copy()

    @property
    def yaw(self) -> np.ndarray:
        return self.state["yaw"].copy()

    @property
    def base_velocity(self) -> np.ndarray:
        """(n, 3) v_x, v_y (m/s) and omega_z (rad/s) in the base frame (simulator truth)."""
        s = self.state
        return np.column_stack([s["v"][:, :2], s["omega"][:, 2]])

    @property
    def llc_hidden(self) -> np.ndarray:
        """(n, 256) float32: the LLC's GRU hidden state after its last tick."""
        h = self.policy.model.get_hidden_state()
        if h is None:  # no tick since the policy's creation: the initial (zero) state
            return np.zeros((self.num_envs, self.policy.model.rnn.rnn.hidden_size), np.float32)
        return h[-1].numpy().astype(np.float32, copy=True)

    def heights(self, xy: np.ndarray, robots: np.ndarray | None = None) -> np.ndarray:
        """(k, m) ground heights at (k, m, 2) map points of robots `robots` (all n when None)
        in each one's own world: the static height grid, raised by that robot's moving boxes."""
        xy = np.asarray(xy, float)
        static = self.world.height(xy)
        rows = slice(None) if robots is None else np.asarray(robots, int)
        active = self.boxes.active[rows]
        if not active.any():
            return static
        b = self.boxes
        mine = MovingBoxes(centers=b.centers[rows], half_size=b.half_size[rows],
                           height=b.height[rows], speed=b.speed[rows], active=active)
        return np.maximum(static, mine.tops(xy))

    def _ground(self, xy: np.ndarray) -> np.ndarray:
        """observe's ground callable: (n, 2) or (n, m, 2) points, one row per robot."""
        xy = np.asarray(xy, float)
        return self.heights(xy[:, None])[:, 0] if xy.ndim == 2 else self.heights(xy)

    # --- episodes ------------------------------------------------------------------------
    def reset(self, ids: np.ndarray, starts: np.ndarray,
              box_seeds: np.ndarray | None = None) -> None:
        """Stand robots `ids` at (k, 3) starts (x, y, yaw), LLC memory cleared; with moving
        boxes, draw each robot's from its `box_seeds` entry (else from the env's generator)."""
        ids = np.asarray(ids, dtype=int)
        starts = np.asarray(starts, float).reshape(-1, 3)
        k, noise = len(ids), self.cfg.llc_env.noise
        ground = self.world.height(starts[:, :2])
        self.batch.reset(ids=ids)
        for j, i in enumerate(ids):
            self.qpos[i] = standing_qpos(self.model, self.index, starts[j, 0], starts[j, 1],
                                         starts[j, 2], ground[j] + SPAWN_CLEARANCE)
        self.qvel[ids] = 0.0
        self.height_offset[ids] = self.rng.normal(0.0, noise.height_offset, k)
        self.phase[ids] = self.rng.random(k)
        self.leg_targets[ids] = rc.DEFAULT_LEG_POSITIONS
        self.leg_targets_1[ids] = rc.DEFAULT_LEG_POSITIONS
        self.leg_targets_2[ids] = rc.DEFAULT_LEG_POSITIONS
        self.wheel_targets[ids] = 0.0
        self.actions[ids] = 0.0
        self.commands[ids] = 0.0
        self.qd_legs_prev[ids] = 0.0
        self.fallen[ids] = False
        self.collided[ids] = False
        self.llc_reward[ids] = 0.0
        self._reset_llc_memory(ids)
        if self.cfg.max_boxes:
            self._reset_boxes(ids, starts[:, :2], box_seeds)
        self.batch.forward(ids=ids)
        self.state = self._state()

    def _reset_llc_memory(self, ids: np.ndarray) -> None:
        done = torch.zeros(self.num_envs)
        done[torch.as_tensor(ids)] = 1.0
        with torch.inference_mode():  # the hidden state is an inference tensor
            self.policy.model.reset(done)

    def _reset_boxes(self, ids: np.ndarray, robot_xy: np.ndarray,
                     box_seeds: np.ndarray | None) -> None:
        m = self.cfg.max_boxes
        for j, i in enumerate(ids):
            rng = self.rng if box_seeds is None else np.random.default_rng(int(box_seeds[j]))
            drawn = MovingBoxes.sample(rng, self.world, robot_xy[j:j + 1], m)
            for name in BOX_ROWS:
                getattr(self.boxes, name)[i] = getattr(drawn, name)[0]
            # the world's open ground, which limits how the boxes move: every robot's
            self.boxes.clearance, self.boxes.origin = drawn.clearance, drawn.origin
            self.boxes.resolution = drawn.resolution
        size = geom_sizes(self.boxes)[ids]  # (k, m, 3) half sides
        self.geom_size[np.ix_(ids, self.box_geoms)] = size
        self.geom_rbound[np.ix_(ids, self.box_geoms)] = np.linalg.norm(size, axis=-1)
        self.geom_aabb[np.ix_(ids, self.box_geoms)] = np.concatenate(
            [np.zeros_like(size), size], -1)
        self.mocap_pos[np.ix_(ids, self.mocap_ids)] = mocap_positions(self.boxes)[ids]

    # --- stepping ------------------------------------------------------------------------
    def step(self, commands: np.ndarray) -> None:
        """Hold (n, 3) velocity commands for one HLC step (0.1 s); then `fallen`, `collided`
        and `llc_reward` describe that step."""
        self.commands = np.asarray(commands, float).reshape(self.num_envs, 3).copy()
        scales = self.cfg.llc_env.rewards
        self.fallen[:] = False
        self.collided[:] = False
        self.llc_reward[:] = 0.0
        for _ in range(TICKS_PER_STEP):
            s = self._tick()
            reward, _ = weighted_terms(self._reward_terms(s, self._tau_sq, self._rollable()),
                                       scales)
            self.llc_reward += reward / TICKS_PER_STEP
            self.fallen |= s["fallen"]
            self.collided |= self._collisions()
            self.qd_legs_prev = self.qvel[:, self.index.dof_adr[:NUM_LEG]].copy()

    def _tick(self) -> dict:
        """One 50 Hz LLC step for every robot; returns the state after it."""
        heights = observe.height_scan(self.qpos, self.xpos, self.rl, self.state["yaw"],
                                      self._ground)
        obs = self._student_observation(heights, self.cfg.llc_env.noise)
        self.actions = np.clip(self.policy.act(obs), -5.0, 5.0)  # as LLCEnv.step
        new_legs, new_wheels = layout.actions_to_targets(self.actions, self.commands,
                                                         self.phase, self.policy.lateral_lift)
        self.phase = layout.advance_phase(self.phase)
        self._tau_sq = self._apply_targets(new_legs, new_wheels)
        if self.cfg.max_boxes:
            self.boxes.advance(self.xy, rc.LLC_DT)
            self.mocap_pos[:, self.mocap_ids] = mocap_positions(self.boxes)
        self.state = self._state()
        return self.state

    def _collisions(self) -> np.ndarray:
        """(n,) bool: a robot-world contact of a body other than a wheel, or of a wheel on a
        near-vertical face (the batch's last substep's contacts)."""
        out = np.zeros(self.num_envs, bool)
        for i in range(self.num_envs):
            d = self._contacts = self.batch.get_data(i, self._contacts)
            if not d.ncon:
                continue
            kind = self.geom_kind[d.contact.geom[:d.ncon]]  # (k, 2)
            with_world = (kind == _WORLD).sum(axis=1) == 1  # not the robot with itself
            wall = np.abs(d.contact.frame[:d.ncon, 2]) < WALL_NORMAL_Z
            hit = (kind == _BODY).any(axis=1) | ((kind == _WHEEL).any(axis=1) & wall)
            out[i] = (with_world & hit).any()
        return out

    def _state(self) -> dict:
        return observe.robot_state(self.qpos, self.qvel, self.cfrc_ext, self.rl, self._ground)

    def _rollable(self) -> np.ndarray:
        return np.isin(self.world.tile_at(self.xy), ROLLABLE_TILES).astype(float)
