"""LLC training environment: the robot on parameterized terrains, vectorized on
`mujoco.batch.Batch`, implementing rsl-rl-lib's `VecEnv` contract.

One policy step (50 Hz) = `LLC_DT / physics_dt` physics steps (config: 200 Hz for training,
the twin's 400 Hz for evaluation) with the actuator model of `sim/` in the loop and a
per-robot command latency. Observations: "teacher" (noiseless proprioception,
privileged state, heights) and "student" (noisy IMU, encoders, heights), layouts in layout.py.
"""

import mujoco
import mujoco.batch
import numpy as np
import torch
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from policies.llc import layout, observe
from policies.llc.training import stepping
from policies.llc.training.curriculum import TerrainCurriculum
from policies.llc.training.recipe import LLCEnvConfig
from policies.llc.training.terrain import (
    BORDER,
    LEVELS,
    ROLLABLE_TYPES,
    STAIRS_TYPES,
    TILE,
    TYPES,
    Terrain,
)
from policies.llc.training.told import TOLD_TEACHER_GROUP, told_observation
from sim.actuators import NUM_LEG, ActuatorModel
from sim.robot import constants as rc
from sim.robot import robot_xml_path
from sim.world import configure_physics, quiet_attach, standing_qpos


def build_training_model(terrain: Terrain, physics_dt: float = rc.PHYSICS_DT) -> mujoco.MjModel:
    spec = mujoco.MjSpec()
    configure_physics(spec)
    spec.option.timestep = physics_dt
    terrain.add_to_spec(spec)
    robot = mujoco.MjSpec.from_file(robot_xml_path())
    for key in list(robot.keys):
        robot.delete(key)
    with quiet_attach():
        spec.worldbody.add_frame().attach_body(robot.body(rc.BASE_BODY), "", "")
        return spec.compile()


def sample_commands(rng: np.random.Generator, k: int, scale: float, cfg: LLCEnvConfig
                    ) -> np.ndarray:
    """(k, 3) commands: uniform in scale x the ranges, v_y only in a share of them, some
    standing still, turn rates capped by the centripetal acceleration |v_x omega_z|."""
    lo = np.array([v[0] for v in layout.COMMAND_RANGES.values()])
    hi = np.array([v[1] for v in layout.COMMAND_RANGES.values()])
    cmd = rng.uniform(lo, hi, (k, 3)) * scale
    cmd[rng.random(k) >= cfg.lateral_probability, 1] = 0.0
    omega_max = cfg.max_turn_acceleration / np.maximum(np.abs(cmd[:, 0]), 1e-6)
    cmd[:, 2] = np.clip(cmd[:, 2], -omega_max, omega_max)
    cmd[rng.random(k) < cfg.standing_probability] = 0.0
    return cmd


STAIRS_COLUMNS = tuple(TYPES.index(t) for t in STAIRS_TYPES)
SUCCESS_FILTER = 0.2  # weight of a new velocity sample in the filtered velocity (50 Hz)


class LLCEnv(VecEnv, stepping.LLCStepping):
    """Vectorized locomotion training environment (rsl-rl-lib VecEnv)."""

    def __init__(self, cfg: LLCEnvConfig | None = None):
        self.cfg = cfg or LLCEnvConfig()
        c = self.cfg
        self.num_envs = c.num_envs
        self.num_actions = layout.NUM_ACTIONS
        self.max_episode_length = int(round(c.episode_s / rc.LLC_DT))
        self.device = "cpu"
        self.rng = np.random.default_rng(c.seed)
        self.terrain = Terrain.generate(c.terrain_seed)
        self.model = build_training_model(self.terrain, c.physics_dt)
        self.substeps = round(rc.LLC_DT / c.physics_dt)
        self.rl = observe.RobotLayout.from_model(self.model)
        self.index = self.rl.index
        self.batch = mujoco.batch.Batch(self.model, c.num_envs, nthread=c.num_threads,
                                        persistent=True)
        b = self.batch
        self.qpos, self.qvel = b.bind("qpos"), b.bind("qvel")
        self.ctrl, self.qfrc_applied = b.bind("ctrl"), b.bind("qfrc_applied")
        self.friction = b.expand("geom_friction")
        self.body_mass = b.expand("body_mass")
        self.nominal_base_mass = float(self.model.body_mass[self.index.base_body])
        self.world_geoms = np.flatnonzero(self.model.geom_bodyid == 0)
        self.knee_columns, self.knee_threshold = stepping.knee_limits(c.knee_threshold)
        self.actuators = ActuatorModel(c.num_envs)
        self.curriculum = TerrainCurriculum(len(TYPES), LEVELS, c.curriculum, c.seed,
                                            STAIRS_COLUMNS)
        n = c.num_envs
        self.episode_length_buf = torch.zeros(n, dtype=torch.long)
        # steps since each robot's reset; episode_length_buf may start at random lengths
        # (rsl-rl's init_at_random_ep_len), which must not enter the success scores
        self.scored_steps = np.zeros(n)
        self.commands = np.zeros((n, 3))
        self.phase = np.zeros(n)  # gait clock (layout.GAIT_PERIOD_S)
        self.actions = np.zeros((n, 16))
        self.leg_targets = np.tile(rc.DEFAULT_LEG_POSITIONS, (n, 1))
        self.leg_targets_1 = self.leg_targets.copy()
        self.leg_targets_2 = self.leg_targets.copy()
        self.wheel_targets = np.zeros((n, 4))
        self.latency = np.zeros(n, dtype=int)
        self.height_offset = np.zeros(n)
        self.tile = (np.zeros(n, int), np.zeros(n, int))
        self.rollable_types = np.isin(TYPES, ROLLABLE_TYPES).astype(float)
        self.success_sum = np.zeros(n)
        self.v_filtered = np.zeros((n, 2))
        self.push_timer = np.zeros(n)
        self.qd_legs_prev = np.zeros((n, NUM_LEG))
        self.command_scale = c.command_scale_start
        self.positive_power = np.zeros(n)  # W, mean over the last policy step's substeps
        self.wheel_circulation = np.zeros(n)  # W, likewise (metrics.circulating_power)
        self.leg_power = np.zeros(n)  # W, likewise: positive power of the leg joints
        # what ended each robot's last step if it fell (observe.robot_state's fall_causes),
        # read by the bench before the reset has moved the robot away
        self.fall_causes = {k: np.zeros(n, dtype=bool) for k in observe.FALL_CAUSES}
        # Evaluation overrides (bench/llc.py): fixed tiles, commands and headings, no pushes.
        self.fixed_tiles: tuple[np.ndarray, np.ndarray] | None = None
        self.fixed_commands: np.ndarray | None = None
        self.fixed_yaws: np.ndarray | None = None
        self._reset_envs(np.arange(n))
        self._obs = self._observations()

    # --- VecEnv contract -----------------------------------------------------------------
    def get_observations(self) -> TensorDict:
        return self._obs

    def step(self, actions: torch.Tensor):
        c, n, idx = self.cfg, self.num_envs, self.index
        self.actions = np.clip(actions.detach().cpu().numpy().astype(float), -5.0, 5.0)
        new_legs, new_wheels = layout.actions_to_targets(self.actions, self.commands,
                                                         self.phase, c.gait_lateral_lift)
        self.phase = layout.advance_phase(self.phase)  # observed with the next step's targets
        tau_sq = self._apply_targets(new_legs, new_wheels)
        self.episode_length_buf += 1
        self.scored_steps += 1

        state = self._state()
        reward, terms = self._rewards(state, tau_sq)
        self.success_sum += self._success(state)
        terminated = state["fallen"]
        self.fall_causes = state["fall_causes"]
        time_out = (self.episode_length_buf.numpy() >= self.max_episode_length) | state[
            "out_of_bounds"]
        done = terminated | time_out
        log = {f"/reward/{k}": float(v.mean()) for k, v in terms.items()}
        done_ids = np.flatnonzero(done)
        if len(done_ids):
            scores = self.success_sum[done_ids] / self.scored_steps[done_ids]
            self.curriculum.update(self.tile[0][done_ids], self.tile[1][done_ids], scores)
            log["/episode/fall_rate"] = float(terminated[done_ids].mean())
            log["/episode/success"] = float(scores.mean())
            self._adapt_command_scale(scores)
            self._reset_envs(done_ids)
        log["/curriculum/command_scale"] = self.command_scale
        self._resample_commands(self.rng.random(n) < c.resample_probability)
        if self.fixed_commands is None:
            self._push()
        self.qd_legs_prev = self.qvel[:, idx.dof_adr[:NUM_LEG]].copy()
        levels = self.curriculum.success
        log["/curriculum/mean_open_level"] = float(self.curriculum.open_tiles().sum(1).mean())
        log["/curriculum/tiles_mastered"] = float((np.nan_to_num(levels) >= 0.9).sum())
        self._obs = self._observations()
        extras = {"time_outs": torch.as_tensor(time_out & ~terminated), "log": log}
        return (self._obs, torch.as_tensor(reward, dtype=torch.float32),
                torch.as_tensor(done), extras)

    # --- state, rewards, observations ----------------------------------------------------
    def _state(self) -> dict:
        s = observe.robot_state(self.qpos, self.qvel, self.batch.bind("cfrc_ext"), self.rl,
                                self.terrain.height)
        base_xy = self.qpos[:, self.index.base_qpos_adr:self.index.base_qpos_adr + 2]
        # leaving the terrain (into the outer half of its flat border) ends the episode as a
        # time-out, not as a failure
        margin = BORDER / 2
        s["out_of_bounds"] = ~((base_xy > -margin) & (base_xy < [len(TYPES) * TILE + margin,
                                                                 LEVELS * TILE + margin])).all(1)
        return s

    def _rewards(self, s: dict, tau_sq: np.ndarray) -> tuple[np.ndarray, dict]:
        rollable = self.rollable_types[self.tile[0]]
        return stepping.weighted_terms(self._reward_terms(s, tau_sq, rollable),
                                       self.cfg.rewards)

    def _success(self, s: dict) -> np.ndarray:
        """nu: 1 where the velocity tracking error is below 20 % of the command (or 0.1 m/s).

        The velocity is low-passed first (first order, ~1.6 Hz), as the paper filters state
        measurements, so that vibrations of the base do not count as tracking errors.
        """
        self.v_filtered += SUCCESS_FILTER * (s["v"][:, :2] - self.v_filtered)
        cmd = self.commands[:, :2]
        err = np.linalg.norm(self.v_filtered - cmd, axis=1)
        return (err < np.maximum(0.2 * np.linalg.norm(cmd, axis=1), 0.1)).astype(float)

    def _observations(self) -> TensorDict:
        noise, n = self.cfg.noise, self.num_envs
        s = self._state()
        xpos = self.batch.bind("xpos")
        heights = observe.height_scan(self.qpos, xpos, self.rl, s["yaw"], self.terrain.height)
        normals = self.terrain.normal(xpos[:, self.rl.wheel_bodies, :2])
        teacher = observe.teacher_observation(
            self.qpos, self.qvel, s, self.rl, heights, normals, self.actions, self.commands,
            self.phase, self.friction[:, self.world_geoms[0], 0], self.actuators.c1[:, 0],
            self.actuators.c2[:, 0])

        student = self._student_observation(heights, noise)
        groups = {"teacher": torch.from_numpy(teacher), "student": torch.from_numpy(student)}
        if self.cfg.actor_told_friction is not None:
            groups[TOLD_TEACHER_GROUP] = torch.from_numpy(
                told_observation(teacher, self.cfg.actor_told_friction))
        return TensorDict(groups, batch_size=[n])

    def curriculum_state(self) -> dict:
        """Terrain and command curricula, kept with the training state so that a resumed run
        or a new stage goes on where its source stopped instead of back at flat ground and
        half-range commands."""
        return {"terrain": self.curriculum.state(), "command_scale": self.command_scale}

    def load_curriculum_state(self, state: dict) -> None:
        self.curriculum.load_state(state["terrain"])
        self.command_scale = float(state["command_scale"])

    def over_tile_types(self, columns: tuple[int, ...]) -> np.ndarray:
        """(n,) bool: the robots whose base is over a tile of one of the terrain `columns`
        (indices into TYPES) now; a robot leaves its spawn tile within seconds."""
        base_xy = self.qpos[:, self.index.base_qpos_adr:self.index.base_qpos_adr + 2]
        return np.isin(self.terrain.type_at(base_xy), columns)

    def evaluate(self, types: np.ndarray, levels: np.ndarray, commands: np.ndarray | None,
                 seed: int | list[int] | None = None, yaws: np.ndarray | None = None) -> None:
        """Reset every robot onto the given tiles, with fixed commands (None: random ones) and
        headings (rad; None: random ones). `seed` restarts the random draws first (robots,
        noise, random commands), so that two policies evaluated from the same seed meet the
        same robots, whatever came before."""
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.fixed_tiles = (np.asarray(types), np.asarray(levels))
        self.fixed_yaws = None if yaws is None else np.asarray(yaws, float)
        self.fixed_commands = None if commands is None else np.asarray(commands, float)
        self._reset_envs(np.arange(self.num_envs))
        self._obs = self._observations()

    # --- resets, commands, randomization --------------------------------------------------
    def _reset_envs(self, ids: np.ndarray) -> None:
        c, r, rng, k = self.cfg, self.cfg.randomization, self.rng, len(ids)
        if self.fixed_tiles is not None:
            types, levels = self.fixed_tiles[0][ids], self.fixed_tiles[1][ids]
        else:
            types, levels = self.curriculum.sample(k)
        self.tile[0][ids], self.tile[1][ids] = types, levels
        centers = self.terrain.tile_center(types, levels) + rng.uniform(-0.3, 0.3, (k, 2))
        yaws = rng.uniform(-np.pi, np.pi, k)  # drawn either way: the same robots follow
        if self.fixed_yaws is not None:
            yaws = self.fixed_yaws[ids]
        ground = self.terrain.height(centers)
        self.batch.reset(ids=ids)
        for j, i in enumerate(ids):
            self.qpos[i] = standing_qpos(self.model, self.index, *centers[j], yaws[j],
                                         ground[j] + 0.03)
        self.qvel[ids] = 0.0
        self.friction[np.ix_(ids, self.world_geoms)] = rng.uniform(*r.friction, (k, 1, 1)) * [
            1.0, 0.02 / r.friction[1], 0.002 / r.friction[1]]
        self.body_mass[ids, self.index.base_body] = self.nominal_base_mass + rng.uniform(
            *r.payload_kg, k)
        gains = rng.uniform(*r.pd_gain_scale, (k, 1))
        base = ActuatorModel(1)
        self.actuators.kp[ids] = base.kp * gains
        self.actuators.kd[ids] = base.kd * gains
        self.actuators.c1[ids] = rng.uniform(*r.coulomb_c1, (k, 1))
        self.actuators.c2[ids] = rng.uniform(*r.stick_c2, (k, 1))
        lo, hi = (round(t / c.physics_dt) for t in r.latency_s)
        self.latency[ids] = rng.integers(lo, hi + 1, k)
        self.height_offset[ids] = rng.normal(0.0, c.noise.height_offset, k)
        self.phase[ids] = rng.random(k)
        self.push_timer[ids] = rng.uniform(0, r.push_interval_s, k)
        self.leg_targets[ids] = rc.DEFAULT_LEG_POSITIONS
        self.leg_targets_1[ids] = rc.DEFAULT_LEG_POSITIONS
        self.leg_targets_2[ids] = rc.DEFAULT_LEG_POSITIONS
        self.wheel_targets[ids] = 0.0
        self.actions[ids] = 0.0
        self.qd_legs_prev[ids] = 0.0
        self.episode_length_buf[torch.as_tensor(ids)] = 0
        self.success_sum[ids] = 0.0
        self.scored_steps[ids] = 0.0
        self.v_filtered[ids] = 0.0
        mask = np.zeros(self.num_envs, bool)
        mask[ids] = True
        self._resample_commands(mask)
        self.batch.forward(ids=ids)

    def _resample_commands(self, mask: np.ndarray) -> None:
        k = int(mask.sum())
        if not k:
            return
        scale = 1.0 if self.fixed_commands is not None else self.command_scale
        cmd = sample_commands(self.rng, k, scale, self.cfg)
        self.commands[mask] = cmd if self.fixed_commands is None else self.fixed_commands[mask]

    def _adapt_command_scale(self, scores: np.ndarray) -> None:
        """Command curriculum: widen the command ranges while episodes track well."""
        c = self.cfg
        if scores.mean() > c.command_success_up:
            self.command_scale = min(1.0, self.command_scale + c.command_scale_step)
        elif scores.mean() < c.command_success_down:
            self.command_scale = max(c.command_scale_start, self.command_scale
                                     - c.command_scale_step)

    def _push(self) -> None:
        r = self.cfg.randomization
        self.push_timer -= rc.LLC_DT
        due = np.flatnonzero(self.push_timer <= 0)
        if len(due):
            d = self.index.base_dof_adr
            self.qvel[due, d:d + 2] += self.rng.uniform(-r.push_speed, r.push_speed,
                                                        (len(due), 2))
            self.push_timer[due] = r.push_interval_s
