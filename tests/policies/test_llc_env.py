"""The LLC training environment: contract, shapes, scaling, terrain, curriculum."""

from dataclasses import asdict, replace

import mujoco
import numpy as np
import pytest
import torch

from policies.llc import layout, observe
from policies.llc.training.curriculum import TerrainCurriculum
from policies.llc.training.env import STAIRS_COLUMNS, LLCEnv, build_training_model, sample_commands
from policies.llc.training.recipe import CurriculumConfig, LLCEnvConfig, RewardScales
from policies.llc.training.terrain import (
    BORDER,
    LEVELS,
    RESOLUTION,
    TILE,
    TYPES,
    Terrain,
    level_parameter,
)
from sim.robot import constants as rc


@pytest.fixture(scope="module")
def env():
    torch.set_num_threads(1)
    return LLCEnv(LLCEnvConfig(num_envs=8, num_threads=1))


def test_reset_and_step_shapes_without_nan(env):
    obs = env.get_observations()
    assert obs["teacher"].shape == (8, layout.TEACHER_OBS_DIM)
    assert obs["student"].shape == (8, layout.STUDENT_OBS_DIM)
    for _ in range(20):
        obs, reward, done, extras = env.step(torch.zeros(8, layout.NUM_ACTIONS))
    assert reward.shape == (8,) and done.shape == (8,)
    assert not torch.isnan(obs["teacher"]).any() and not torch.isnan(obs["student"]).any()
    assert "time_outs" in extras and "/reward/survival" in extras["log"]
    assert env.max_episode_length == 500  # 10 s at 50 Hz


def test_every_reward_term_is_logged_and_power_is_what_the_bench_counts():
    # the circulation term is off in the recipe: switched on here
    scales = RewardScales(wheel_power_circulation=2e-3, idle_leg_power=3e-3, lin_vel_error=0.5)
    env = LLCEnv(LLCEnvConfig(num_envs=2, num_threads=1, rewards=scales))
    # robot 0 on flat ground, robot 1 on a 25 deg descent, both driving off at 1 m/s with the
    # front wheels aimed faster than the hind ones, so that some wheels brake
    env.evaluate(np.array([TYPES.index("flat"), TYPES.index("slope_down")]),
                 np.array([0, LEVELS - 1]), np.array([[1.0, 0.0, 0.0]] * 2), seed=0)
    actions = torch.zeros(2, layout.NUM_ACTIONS)
    actions[:, 12:14], actions[:, 14:] = 1.0, -1.0
    for _ in range(5):
        _, _, _, extras = env.step(actions)
    assert {f"/reward/{name}" for name in asdict(scales)} <= set(extras["log"])
    # it is the positive mechanical power that the COT of `bench llc` divides
    assert env.positive_power.min() > 0.0
    # the circulating wheel power is a part of the wheels' power, which is a part of it all
    assert (env.wheel_circulation >= 0.0).all()
    assert (env.wheel_circulation <= env.positive_power).all()
    # ... and it is charged on rollable ground only: robot 0's half of the mean, not robot 1's
    assert env.wheel_circulation.min() > 0.0
    assert extras["log"]["/reward/wheel_power_circulation"] == pytest.approx(
        -2e-3 * env.wheel_circulation[0] / 2)
    # the legs' positive power is the rest of it, charged likewise on flat ground only (the
    # prior only drives for a straight command)
    assert (env.leg_power > 0.0).all() and (env.leg_power < env.positive_power).all()
    assert extras["log"]["/reward/idle_leg_power"] == pytest.approx(-3e-3 * env.leg_power[0] / 2)
    # the velocity error is taken on the horizontal base velocity against the command
    v_xy = env._state()["v"][:, :2]
    assert extras["log"]["/reward/lin_vel_error"] == pytest.approx(
        -0.5 * np.linalg.norm(v_xy - [1.0, 0.0], axis=1).mean())


def test_standing_on_flat_ground_observes_gravity_and_flat_heights(env):
    env.evaluate(np.zeros(8, int), np.zeros(8, int), np.zeros((8, 3)))
    for _ in range(25):
        obs, *_ = env.step(torch.zeros(8, layout.NUM_ACTIONS))
    teacher = obs["teacher"].numpy()
    start = sum(n for name, n in layout.TEACHER_TERMS[:1])
    gravity = teacher[:, start:start + 3]
    assert gravity == pytest.approx(np.tile([0, 0, -1.0], (8, 1)), abs=0.05)
    heights = teacher[:, -layout.NUM_HEIGHTS:]
    assert np.abs(heights).max() < 0.1  # base ~0.56 m over flat ground


def test_action_scaling_to_targets():
    actions = np.zeros((1, 16))
    actions[0, 0] = 1.0
    actions[0, 12:] = 0.5
    legs, wheels = layout.actions_to_targets(actions, np.zeros((1, 3)), np.zeros(1),
                                             layout.GAIT_LIFT)
    assert legs[0, 0] == pytest.approx(rc.DEFAULT_LEG_POSITIONS[0] + layout.LEG_ACTION_SCALE)
    assert legs[0, 1:] == pytest.approx(rc.DEFAULT_LEG_POSITIONS[1:])
    assert wheels[0] == pytest.approx([0.5 * layout.WHEEL_ACTION_SCALE] * 4)


def test_feedforward_rolls_and_turns_at_the_command():
    # 1.4 m/s forward on 0.14 m wheels: 10 rad/s each, default posture.
    # 0.15 rad/s, below the stepping turn: skid-steer, the wheels 0.26 m left of the centre
    # roll at -2.33 x 0.15 x 0.26 m/s (-0.6491 rad/s), the right ones at +0.6491; the HAA
    # joints lean by 0.3 x 0.15 / 0.5 = 0.09 rad, front +, hind -; no gait.
    # 1 rad/s, a stepping turn: kinematic differential (0.26 / 0.14 = 1.8571 rad/s), no
    # lean; at phase 0 LF + RH start their swing with HAA -A of their own hip speed, RF + LH
    # their stance with +A: the hips 0.30 m ahead move sideways at +0.3 m/s, the hind ones
    # at -0.3, A = 3 x 0.3 x 0.3 / (4 x 0.45891) = 0.1471 rad.
    # -0.35 rad/s, half stepped: gain 2.33 - 1.33 / 2 = 1.665 (left +1.0822 rad/s), half the
    # lean of -0.21 (-0.105 front), and a sweep of half the turn, A = -0.0257 at the front.
    legs, wheels = layout.actions_to_targets(np.zeros((4, 16)), np.array(
        [[1.4, 0.0, 0.0], [0.0, 0.0, 0.15], [0.0, 0.0, 1.0], [0.0, 0.0, -0.35]]), np.zeros(4),
        layout.GAIT_LIFT)
    assert wheels[0] == pytest.approx([10.0] * 4)
    assert legs[0] == pytest.approx(rc.DEFAULT_LEG_POSITIONS)
    left = np.array([leg[0] == "L" for leg in rc.LEGS])
    for row, left_speed in ((1, -0.6491), (2, -1.8571), (3, 1.0822)):
        assert wheels[row][left] == pytest.approx([left_speed] * 2, abs=1e-4)
        assert wheels[row][~left] == pytest.approx([-left_speed] * 2, abs=1e-4)
    haa = [rc.LEG_JOINTS.index(f"{leg}_HAA") for leg in rc.LEGS]  # LF, RF, LH, RH
    offsets = legs - rc.DEFAULT_LEG_POSITIONS
    assert offsets[1][haa] == pytest.approx([0.09, 0.09, -0.09, -0.09])
    assert offsets[2][haa] == pytest.approx([-0.1471, 0.1471, -0.1471, 0.1471], abs=1e-4)
    assert offsets[3][haa] == pytest.approx([-0.105 + 0.0257, -0.105 - 0.0257,
                                             0.105 + 0.0257, 0.105 - 0.0257], abs=1e-4)
    other = np.setdiff1d(np.arange(12), haa)
    assert offsets[1][other] == pytest.approx(np.zeros(8))  # not lifted below 0.2 rad/s


TROT_COMMANDS = np.array([[0.0, 0.6, 0.0], [0.0, 1.2, 0.0], [0.0, 0.1, 0.0], [1.0, 0.0, 0.15],
                          [0.0, 0.0, 1.0]])
TROT_PHASES = np.array([0.125, 0.0, 0.25, 0.3, 0.125])


def test_trot_gait_by_hand():
    # A lateral lift of 0.25 (GAIT_LIFT, the fresh teacher's).
    # v_y = 0.6 m/s: HAA sweep A = 3 x 0.6 x 0.3 / (4 x 0.459) = 0.294 rad, full lift 0.25.
    # At phase 0.125 the pair LF + RH is a quarter into its swing: HAA -A (1 - 2 x 0.25) =
    # -0.147, shortened by 0.25 sin(pi / 4) = 0.177 rad of HFE (front +, hind -) and twice
    # that of KFE; RF + LH are a quarter into their stance: HAA +0.147, not lifted.
    offsets = layout.trot_gait(TROT_COMMANDS, TROT_PHASES, lateral_lift=0.25)
    j = {name: i for i, name in enumerate(rc.LEG_JOINTS)}
    lf = [offsets[0, j[f"LF_{x}"]] for x in ("HAA", "HFE", "KFE")]
    rh = [offsets[0, j[f"RH_{x}"]] for x in ("HAA", "HFE", "KFE")]
    rf = [offsets[0, j[f"RF_{x}"]] for x in ("HAA", "HFE", "KFE")]
    assert lf == pytest.approx([-0.1471, 0.1768, -0.3536], abs=1e-4)
    assert rh == pytest.approx([-0.1471, -0.1768, 0.3536], abs=1e-4)
    assert rf == pytest.approx([0.1471, 0.0, 0.0], abs=1e-4)
    assert offsets[1, j["LF_HAA"]] == pytest.approx(-0.35)  # 0.588 clipped at 0.35
    # v_y = 0.1: half the lift, mid-swing (phase 0.25): 0.125 rad of HFE
    assert offsets[2, j["LF_HFE"]] == pytest.approx(0.125)
    assert not offsets[3].any()  # no v_y, a turn slow enough to roll: no gait
    # Turning at 1 rad/s, a quarter into the swing of LF + RH: full lift, and each hip sweeps
    # by its own speed, +0.3 m/s at the front and -0.3 at the back (A = 0.1471): LF -A / 2,
    # RH +A / 2, the stance legs RF +A / 2, LH -A / 2.
    turn = [offsets[4, j[f"{leg}_HAA"]] for leg in rc.LEGS]
    assert turn == pytest.approx([-0.0735, 0.0735, -0.0735, 0.0735], abs=1e-4)
    assert offsets[4, j["LF_HFE"]] == pytest.approx(0.1768, abs=1e-4)
    assert offsets[4, j["RF_HFE"]] == 0.0
    assert layout.advance_phase(0.9) == pytest.approx((0.9 + 0.02 / 0.3) % 1.0)


def test_the_lateral_lift_lifts_the_sideways_trot_only():
    # A lateral lift of 0.5: the sideways rows lift twice as high as with 0.25 (0.5 sin(pi /
    # 4) = 0.3536 rad of HFE a quarter into the swing; 0.25 at mid-swing for v_y = 0.1, half
    # lifted), the sweeps are the same, and the turning trot keeps GAIT_LIFT (0.1768).
    old = layout.trot_gait(TROT_COMMANDS, TROT_PHASES, lateral_lift=0.25)
    new = layout.trot_gait(TROT_COMMANDS, TROT_PHASES, lateral_lift=0.5)
    j = {name: i for i, name in enumerate(rc.LEG_JOINTS)}
    assert new[0, j["LF_HFE"]] == pytest.approx(0.3536, abs=1e-4)
    assert new[0, j["RH_KFE"]] == pytest.approx(0.7071, abs=1e-4)
    assert new[2, j["LF_HFE"]] == pytest.approx(0.25)
    haa = [j[f"{leg}_HAA"] for leg in rc.LEGS]
    assert new[:, haa] == pytest.approx(old[:, haa])
    assert new[4] == pytest.approx(old[4])


def test_the_lateral_lift_blends_into_the_turning_trots_while_turning():
    # v_y = 0.6 with omega_z 0.35 rad/s (the turning trot half in, (0.35 - 0.2) / 0.3) and 1
    # (all in), a quarter into the swing of LF + RH. A lateral lift of 0.5 becomes 0.5 + (0.25
    # - 0.5) 0.5 = 0.375 (0.375 sin(pi / 4) = 0.2652 rad of HFE), then GAIT_LIFT (0.1768);
    # 0.25 lifts 0.25 throughout (0.1768), as before the blend.
    commands = np.array([[0.0, 0.6, 0.0], [0.0, 0.6, 0.35], [0.0, 0.6, 1.0]])
    phases = np.full(3, 0.125)
    lf_hfe = rc.LEG_JOINTS.index("LF_HFE")
    blended = layout.trot_gait(commands, phases, lateral_lift=0.5)[:, lf_hfe]
    assert blended == pytest.approx([0.3536, 0.2652, 0.1768], abs=1e-4)
    assert layout.trot_gait(commands, phases, lateral_lift=0.25)[:, lf_hfe] == pytest.approx(
        [0.1768] * 3, abs=1e-4)


def _zero_action_rates(env, commands: np.ndarray, friction: float, key: str, axis: int):
    """Mean of state[key][:, axis] over seconds 1-3 of zero action on flat ground, and the
    lowest base height on the way."""
    env.evaluate(np.zeros(8, int), np.zeros(8, int), commands)
    env.friction[:, env.world_geoms, 0] = friction
    rates, height = [], []
    for k in range(150):
        env.step(torch.zeros(8, layout.NUM_ACTIONS))
        height.append(env._state()["height"])
        if k >= 50:
            rates.append(env._state()[key][:, axis])
    return np.mean(rates, axis=0), np.min(height)


@pytest.mark.parametrize("lift, slowest", [(0.25, 0.15), (0.5, 0.33)])
def test_zero_actions_step_sideways_on_the_prior(lift, slowest):
    # The lateral trot alone moves the base the commanded way at mu 0.8, payload and gains
    # randomized, and it stays up: 0.26-0.32 m/s either way for +-0.6 with the lift of 0.25,
    # 0.36-0.88 with 0.5.
    env = LLCEnv(LLCEnvConfig(num_envs=8, num_threads=1, gait_lateral_lift=lift))
    commands = np.tile([0.0, 0.6, 0.0], (8, 1))
    commands[4:, 1] = -0.6
    mean, lowest = _zero_action_rates(env, commands, 0.8, "v", 1)
    assert np.all(mean[:4] > slowest) and np.all(mean[4:] < -slowest), mean
    assert lowest > 0.38


def test_zero_actions_drive_forward_on_the_prior(env):
    # The feed-forward alone, with the default posture, rolls the robot at about the command
    env.evaluate(np.zeros(8, int), np.zeros(8, int), np.tile([1.0, 0.0, 0.0], (8, 1)))
    for _ in range(100):
        env.step(torch.zeros(8, layout.NUM_ACTIONS))
    v = env._state()["v"][:, 0]
    assert v == pytest.approx(np.ones(8), abs=0.2)


def test_zero_actions_turn_both_ways_on_the_prior(env):
    # At mu 0.7 the stepping turn alone turns in place the commanded way at about the
    # command, payload and gains randomized: 0.71-0.89 rad/s for +1 and -0.59..-1.26 for -1
    # over seconds 1-3, where rolling on the skid-steer prior turned at about
    # half of it. The base stays above 0.47 m (target 0.55 m).
    commands = np.tile([0.0, 0.0, 1.0], (8, 1))
    commands[4:, 2] = -1.0
    rate, lowest = _zero_action_rates(env, commands, 0.7, "omega", 2)
    assert np.all(rate[:4] > 0.5) and np.all(rate[4:] < -0.5), rate
    assert lowest > 0.42


def test_sampled_turn_rates_are_capped_by_the_centripetal_acceleration():
    cfg = LLCEnvConfig()
    cmd = sample_commands(np.random.default_rng(0), 20000, 1.0, cfg)
    assert np.all(np.abs(cmd[:, 0] * cmd[:, 2]) <= cfg.max_turn_acceleration + 1e-9)
    slow = np.abs(cmd[:, 0]) < 1.0  # below 2.5 / 1.5 m/s the full range stays reachable
    assert np.abs(cmd[slow, 2]).max() > 1.4
    fast = np.abs(cmd[:, 0]) > 2.4  # 2.5 m^2/s^2 / 2.5 m/s = 1 rad/s at the top speed
    assert 0.95 < np.abs(cmd[fast, 2]).max() <= 2.5 / 2.4
    assert 0.09 < np.mean(~cmd.any(1)) < 0.11  # 10 % standing still
    # 30 % draw a sideways component, and a standing command (10 %) zeroes it again: 27 %
    assert 0.26 < np.mean(cmd[:, 1] != 0.0) < 0.28
    half = sample_commands(np.random.default_rng(0), 20000, 1.0,
                           replace(cfg, lateral_probability=0.5))
    assert 0.44 < np.mean(half[:, 1] != 0.0) < 0.46  # 0.5 x 0.9


def test_contacts_take_the_terrain_friction_not_the_wheels():
    # MuJoCo's default takes the larger of the two geoms' friction: the wheels' 0.9 used to
    # override every randomized ground friction below it
    model = build_training_model(Terrain.generate(0), 0.005)
    data = mujoco.MjData(model)
    ground = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "terrain_ground")
    model.geom_friction[ground, 0] = 0.4
    data.qpos[2] -= 0.02  # wheels pressed into the flat start tile's plane
    mujoco.mj_forward(model, data)
    wheels = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in rc.WHEEL_GEOMS}
    frictions = [c.friction[0] for c in data.contact[:data.ncon]
                 if ground in c.geom and wheels & set(c.geom)]
    assert len(frictions) >= 4 and np.allclose(frictions, 0.4)


def test_terrain_heights_match_the_simulated_geometry(env):
    data = mujoco.MjData(env.model)
    mujoco.mj_forward(env.model, data)
    rng = np.random.default_rng(0)
    geomid = np.zeros(1, dtype=np.int32)
    errors = []
    for x, y in rng.uniform([0.2, 0.2], [len(TYPES) * TILE - 0.2, LEVELS * TILE - 0.2],
                            (400, 2)):
        d = mujoco.mj_ray(env.model, data, np.array([x, y, 10.0]), np.array([0, 0, -1.0]),
                          np.array([1, 0, 0, 0, 0, 0], np.uint8), 1, -1, geomid)
        errors.append(abs(10.0 - d - env.terrain.height(np.array([x, y]))))
    assert np.median(errors) < 0.005 and np.percentile(errors, 90) < 0.03


def test_tile_parameters_span_the_issue_ranges():
    assert level_parameter("bumpy", LEVELS - 1) == pytest.approx(0.14)
    assert level_parameter("slope_up", LEVELS - 1) == pytest.approx(25.0)
    assert level_parameter("step_up", 0) == pytest.approx(0.05)
    assert level_parameter("step_down", LEVELS - 1) == pytest.approx(0.40)
    t = Terrain.generate(0)
    center = t.tile_center(np.array([TYPES.index("step_down")]), np.array([LEVELS - 1]))[0]
    assert t.height(center) == pytest.approx(0.40)  # on the platform
    assert t.height(center + [2.5, 0]) == pytest.approx(0.0)  # past the 1.5 m edge


def test_climbing_tiles_come_back_down_before_their_edge():
    # profiles along +x from the tile centre, level 4 (stairs: 11.67 cm risers; slopes:
    # 11.2 deg): the stairs climb 5 risers from the 2 m landing (treads 0.3 m from 1.0 m out)
    # and go down as many to the edge; the valley climbs 1.3 m of slope to its ridge and as
    # much back down
    t = Terrain.generate(0)
    riser, grade = level_parameter("stairs_up", 4), np.tan(np.radians(level_parameter(
        "slope_up", 4)))
    stairs = t.tile_center(np.array([TYPES.index("stairs_up")]), np.array([4]))[0]
    along = np.array([0.55, 1.15, 2.35, 2.65, 3.85])
    assert t.height(stairs + np.c_[along, 0 * along]) == pytest.approx(
        [0.0, riser, 5 * riser, 4 * riser, 0.0], abs=1e-9)
    valley = t.tile_center(np.array([TYPES.index("slope_up")]), np.array([4]))[0]
    along = np.array([0.55, 2.05, 2.45, 3.45])
    assert t.height(valley + np.c_[along, 0 * along]) == pytest.approx(
        grade * np.array([0.0, 1.05, 1.3, 0.55]), abs=1e-9)
    # and the pyramid is the one the robot drives down from its peak (3 m of slope to a 1 m
    # skirt; the samples next to the centre lie 5 cm out)
    top = t.tile_center(np.array([TYPES.index("slope_down")]), np.array([4]))[0]
    assert t.height(top) == pytest.approx(2.95 * grade) and t.height(top + [3.5, 0]) == 0.0


def test_no_tile_meets_its_neighbour_with_more_than_the_highest_step():
    # the rim of a tile meets the next within a step: the largest jump between two 10 cm
    # samples is the 40 cm step
    t = Terrain.generate(0)
    jumps = max(np.abs(np.diff(t.heights, axis=0)).max(), np.abs(np.diff(t.heights, axis=1)).max())
    assert jumps == pytest.approx(level_parameter("step_up", LEVELS - 1))
    n, border = round(TILE / RESOLUTION), round(BORDER / RESOLUTION)
    for ti, kind in enumerate(TYPES):
        for level in range(LEVELS):
            i0, j0 = border + ti * n, border + level * n
            tile = t.heights[i0:i0 + n, j0:j0 + n]
            rim = np.r_[tile[0], tile[-1], tile[:, 0], tile[:, -1]]
            # a step_up pit is framed to its edge: the robot steps down its own height there
            bound = level_parameter(kind, level) + 1e-9 if kind in ("step_up", "bumpy") else 0.03
            assert rim.max() <= bound, (kind, level)


def test_minimal_criterion_filter_keeps_the_learnable_band():
    cur = TerrainCurriculum(2, 3, CurriculumConfig(t_low=0.5, t_high=0.9, exploration=0.0,
                                                   flat_warmup_episodes=0))
    cur.update(np.array([0, 1]), np.array([0, 0]), np.array([0.7, 0.95]))
    w = cur.weights()
    assert w[0, 0] == pytest.approx(0.7)  # inside (t_l, t_h): fitness = success
    assert w[1, 0] == pytest.approx(0.1)  # mastered: kept with a small weight
    assert w[0, 1] == 1.0 and w[1, 1] == 1.0  # opened by a feasible level below, unseen
    assert w[0, 2] == 0.0  # not open yet
    cur.update(np.array([0]), np.array([1]), np.array([0.1]))
    assert cur.weights()[0, 1] == pytest.approx(0.1)  # too hard: kept with a small weight
    assert cur.weights()[0, 2] == 0.0  # ... and the level above it stays shut
    # with no weight for too hard tiles, the filter of the paper drops them
    strict = TerrainCurriculum(2, 3, replace(cur.cfg, too_hard_weight=0.0))
    strict.load_state(cur.state())
    assert strict.weights()[0, 1] == 0.0


def test_a_too_hard_tile_is_played_and_its_level_above_opens_once_it_is_learnt():
    """Like the stairs column before the too-hard weight: level 1 too hard (0.2 <= t_l), the
    level above it shut. Weights 0.1 + 0.5 + 1.0 (flat) and 0.5 + 0.1 (stairs): level 1 gets
    0.1 / 2.2 of the resets, and once its episodes score above t_l the level above opens."""
    cfg = CurriculumConfig(t_low=0.25, t_high=0.8, exploration=0.0, flat_warmup_episodes=0,
                           flat_share=0.0, stairs_share=0.0)
    cur = TerrainCurriculum(2, 3, cfg, seed=3)
    cur.load_state({"success": [[0.9, 0.5, -1], [0.5, 0.2, -1]], "episodes": 0})
    # flat: mastered 0.1, 0.5 in band, level 2 unseen but open (1.0); stairs: 0.5, 0.1, shut
    w = cur.weights()
    assert w == pytest.approx(np.array([[0.1, 0.5, 1.0], [0.5, 0.1, 0.0]]))
    types, levels = cur.sample(22000)
    assert ((types == 1) & (levels == 1)).mean() == pytest.approx(0.1 / 2.2, abs=0.005)
    cur.update(np.array([1] * 3), np.array([1] * 3), np.array([0.6] * 3))
    # 0.2 -> 0.28 -> 0.344 -> 0.395 (ema 0.2): in the band, and stairs level 2 opens
    assert cur.success[1, 1] == pytest.approx(0.3952)
    assert cur.weights()[1, 1] == pytest.approx(0.3952) and cur.weights()[1, 2] == 1.0


def test_the_flat_share_is_added_to_the_flat_column_after_the_warm_up():
    """Weights 0.1 + 0.5 + 1.0 (flat, level 2 unseen but open) and 0.5 + 0.1 (stairs), no
    exploration: the filter alone gives flat 1.6 / 2.2. With a share of 0.25, each of the three
    open flat levels gets 0.25 / 3 on top of 0.75 x its own, and stairs 0.75 x 0.6 / 2.2."""
    cfg = CurriculumConfig(t_low=0.25, t_high=0.8, exploration=0.0, flat_warmup_episodes=0,
                           flat_share=0.25, stairs_share=0.0)
    cur = TerrainCurriculum(2, 3, cfg, seed=4)
    cur.load_state({"success": [[0.9, 0.5, -1], [0.5, 0.2, -1]], "episodes": 0})
    p = cur.probabilities()
    third = 0.25 / 3
    assert p == pytest.approx(np.array([[0.75 * 0.1 / 2.2 + third, 0.75 * 0.5 / 2.2 + third,
                                         0.75 * 1.0 / 2.2 + third],
                                        [0.75 * 0.5 / 2.2, 0.75 * 0.1 / 2.2, 0.0]]))
    assert p[0].sum() == pytest.approx(0.25 + 0.75 * 1.6 / 2.2)  # 0.795
    types, _ = cur.sample(20000)
    assert (types == 0).mean() == pytest.approx(0.795, abs=0.01)
    # during the warm-up only flat level 0 is open, whatever the share
    warm = TerrainCurriculum(2, 3, replace(cfg, flat_warmup_episodes=10))
    assert warm.probabilities()[0, 0] == 1.0


def test_the_stairs_share_is_spread_over_the_stairs_by_the_filter_weights():
    """Filter weights: flat 0.1 + 0.5 + 1.0, bumps 0.5 + 0.1 (level 2 shut), stairs 0.4 + 0.3 +
    1.0 (level 2 unseen but open): 3.9 in all. With shares 0.25 (flat) and 0.2 (stairs), each
    tile keeps 0.55 x its filter share; flat adds 0.25 / 3 a level, stairs 0.2 x w / 1.7."""
    cfg = CurriculumConfig(t_low=0.25, t_high=0.8, exploration=0.0, flat_warmup_episodes=0,
                           flat_share=0.25, stairs_share=0.2)
    cur = TerrainCurriculum(3, 3, cfg, seed=4, stairs_columns=(2,))
    cur.load_state({"success": [[0.9, 0.5, -1], [0.5, 0.2, -1], [0.4, 0.3, -1]], "episodes": 0})
    w = np.array([[0.1, 0.5, 1.0], [0.5, 0.1, 0.0], [0.4, 0.3, 1.0]])
    expected = 0.55 * w / 3.9
    expected[0] += 0.25 / 3
    expected[2] += 0.2 * w[2] / 1.7
    p = cur.probabilities()
    assert p == pytest.approx(expected)
    assert p.sum(1) == pytest.approx([0.2256 + 0.25, 0.0846, 0.2397 + 0.2], abs=1e-4)
    # without stairs columns (a terrain that has none) the share is not drawn
    no_stairs, no_share = (TerrainCurriculum(3, 3, c, seed=4)
                           for c in (cfg, replace(cfg, stairs_share=0.0)))
    for c in (no_stairs, no_share):
        c.load_state(cur.state())
    assert no_stairs.probabilities() == pytest.approx(no_share.probabilities())
    assert no_share.probabilities()[2].sum() == pytest.approx(0.75 * 1.7 / 3.9)
    with pytest.raises(ValueError, match="together at most 1"):
        TerrainCurriculum(3, 3, replace(cfg, flat_share=0.9), stairs_columns=(2,))


def test_the_recipe_shares_are_the_shipped_stages_and_the_env_names_its_stairs():
    # the shipped teacher and student stages drew 25 % of their resets onto flat ground and
    # 15 % onto the stairs (columns stairs_up and stairs_down of the terrain)
    assert (CurriculumConfig().flat_share, CurriculumConfig().stairs_share) == (0.25, 0.15)
    assert [TYPES[i] for i in STAIRS_COLUMNS] == ["stairs_up", "stairs_down"]


def test_curriculum_state_round_trip_keeps_unseen_tiles_unseen():
    cur = TerrainCurriculum(2, 3, CurriculumConfig(exploration=0.0, flat_warmup_episodes=0))
    cur.update(np.array([0]), np.array([0]), np.array([0.7]))
    again = TerrainCurriculum(2, 3, CurriculumConfig(exploration=0.0, flat_warmup_episodes=0))
    again.load_state(cur.state())
    assert again.success[0, 0] == pytest.approx(0.7) and again.episodes == 1
    assert np.isnan(again.success[1, 0]) and np.isnan(again.success[0, 2])
    assert (again.weights() == cur.weights()).all()
    with pytest.raises(ValueError, match=r"shape \(2, 3\), terrain has \(3, 3\)"):
        TerrainCurriculum(3, 3).load_state(cur.state())


def test_a_fresh_curriculum_stays_on_flat_ground_through_its_warm_up():
    cur = TerrainCurriculum(3, 2, CurriculumConfig(flat_warmup_episodes=4), seed=0)
    types, levels = cur.sample(200)
    assert (types == 0).all() and (levels == 0).all()  # exploration included
    cur.update(np.array([0, 0, 0]), np.array([0, 0, 0]), np.array([0.5, 0.5, 0.5]))
    assert cur.warming_up() and cur.open_tiles().sum() == 1
    cur.update(np.array([0]), np.array([0]), np.array([0.5]))  # the fourth episode
    assert not cur.warming_up()
    # flat level 1 (level 0 at 0.5 >= t_l) and level 0 of the other two types
    assert cur.open_tiles().sum() == 4
    types, _ = cur.sample(300)
    assert set(types.tolist()) == {0, 1, 2}
    # a state of a run that predates the warm-up is past it
    old = TerrainCurriculum(3, 2, CurriculumConfig(flat_warmup_episodes=4))
    old.load_state({"success": cur.state()["success"]})
    assert not old.warming_up()


def test_an_evaluation_seed_draws_the_same_robots_whatever_came_before(env):
    def robots():
        return (env.body_mass[:, env.index.base_body].copy(), env.actuators.c1.copy(),
                env.latency.copy(), env.friction[:, env.world_geoms].copy(), env.commands.copy())

    tiles = np.zeros(8, int)
    env.evaluate(tiles, tiles, None, seed=[1, 2])
    first = robots()
    for _ in range(5):  # another history: steps, random actions, another seed's robots
        env.step(torch.rand(8, layout.NUM_ACTIONS))
    env.evaluate(tiles, tiles, None, seed=[1, 3])
    assert not np.array_equal(robots()[0], first[0])
    env.evaluate(tiles, tiles, None, seed=[1, 2])
    for again, before in zip(robots(), first, strict=True):
        assert np.array_equal(again, before)


def test_fixed_headings_turn_the_same_robots(env):
    tiles, yaws = np.zeros(8, int), np.linspace(-3.0, 3.0, 8)
    env.evaluate(tiles, tiles, None, seed=[1, 2])
    mass, commands = env.body_mass[:, env.index.base_body].copy(), env.commands.copy()
    env.evaluate(tiles, tiles, None, seed=[1, 2], yaws=yaws)
    assert env._state()["yaw"] == pytest.approx(yaws, abs=1e-6)
    # the headings replace the drawn ones without shifting any other draw
    assert np.array_equal(env.body_mass[:, env.index.base_body], mass)
    assert np.array_equal(env.commands, commands)
    env.evaluate(tiles, tiles, None, seed=[1, 2])  # and random headings come back
    assert env._state()["yaw"] != pytest.approx(yaws, abs=1e-3)


def test_a_fall_keeps_its_cause_past_the_reset(env):
    # standing robots; then robot 1 is rolled 80 deg onto its side (the base's z axis at
    # cos 80 = 0.17 of vertical, under the 0.3 flip bound) at its standing height, and robot
    # 2's base is put 0.15 m above flat ground (under the 0.2 bound)
    env.evaluate(np.zeros(8, int), np.zeros(8, int), np.zeros((8, 3)), seed=0)
    for _ in range(10):
        env.step(torch.zeros(8, layout.NUM_ACTIONS))
    a = env.index.base_qpos_adr
    roll = np.radians(80.0)
    env.qpos[1, a + 3:a + 7] = [np.cos(roll / 2), np.sin(roll / 2), 0.0, 0.0]
    env.qpos[2, a + 2] = 0.15
    _, _, done, _ = env.step(torch.zeros(8, layout.NUM_ACTIONS))
    assert done.numpy().tolist() == [False, True, True] + [False] * 5
    causes = env.fall_causes
    assert np.flatnonzero(causes["flipped"]).tolist() == [1]
    assert np.flatnonzero(causes["low"]).tolist() == [2]
    # both were reset: the causes are of the step that ended them, not of where they are now
    w, x, y, z = env.qpos[1, a + 3:a + 7]
    assert env.qpos[2, a + 2] > 0.4 and 1 - 2 * (x * x + y * y) > 0.99  # upright again


def test_a_force_on_the_base_is_a_base_contact(env):
    # the same standing robots, with 5 N (over the 1 N contact bound) on robot 3's base only
    env.evaluate(np.zeros(8, int), np.zeros(8, int), np.zeros((8, 3)), seed=0)
    cfrc_ext = np.zeros((8, env.model.nbody, 6))
    cfrc_ext[3, env.index.base_body, 5] = 5.0
    state = observe.robot_state(env.qpos, env.qvel, cfrc_ext, env.rl, env.terrain.height)
    assert np.flatnonzero(state["fall_causes"]["base_contact"]).tolist() == [3]
    assert np.flatnonzero(state["fallen"]).tolist() == [3]


def test_a_staggered_start_scores_episodes_by_their_own_steps(env):
    # rsl-rl's init_at_random_ep_len sets episode lengths at random, so the first time-out
    # comes early; the score of such an episode is over the steps the robot drove. Standing
    # still on flat ground when told to (nu = 1 every step), that is 1, not 3 / 500.
    tiles = np.zeros(8, int)
    env.evaluate(tiles, tiles, np.zeros((8, 3)), seed=0)
    env.episode_length_buf[:] = env.max_episode_length - 3
    for _ in range(3):
        _, _, done, extras = env.step(torch.zeros(8, layout.NUM_ACTIONS))
    assert done.all() and extras["time_outs"].all()
    assert extras["log"]["/episode/success"] == pytest.approx(1.0)
    assert (env.scored_steps == 0).all() and (env.episode_length_buf == 0).all()


def test_unprompted_stepping_costs_wheels_lifted_on_flat_ground_only():
    env = LLCEnv(LLCEnvConfig(num_envs=4, num_threads=1,
                              rewards=RewardScales(unprompted_stepping=1.0)))
    # driving straight on flat ground, stepping sideways on flat ground, driving on a step
    # tile and down a slope
    types = np.array([TYPES.index(t) for t in ("flat", "flat", "step_up", "slope_down")])
    commands = np.array([[1.0, 0.0, 0.0], [0.0, 0.6, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    env.evaluate(types, np.zeros(4, int), commands, seed=0)
    for _ in range(10):
        _, _, _, extras = env.step(torch.zeros(4, layout.NUM_ACTIONS))
    assert extras["log"]["/reward/unprompted_stepping"] == 0.0  # all wheels down
    # all four robots half a metre up: only the first one's four wheels count
    env.qpos[:, env.index.base_qpos_adr + 2] += 0.5
    _, _, _, extras = env.step(torch.zeros(4, layout.NUM_ACTIONS))
    assert extras["log"]["/reward/unprompted_stepping"] == pytest.approx(-4.0 / 4)


def test_wheel_split_costs_hind_wheels_aimed_above_front_ones_on_flat_ground():
    env = LLCEnv(LLCEnvConfig(num_envs=2, num_threads=1,
                              rewards=RewardScales(wheel_split=1.0)))
    types = np.array([TYPES.index("flat"), TYPES.index("slope_down")])
    env.evaluate(types, np.zeros(2, int), np.array([[1.0, 0.0, 0.0]] * 2), seed=0)
    actions = torch.zeros(2, layout.NUM_ACTIONS)
    actions[:, 14:] = 1.0 / layout.WHEEL_ACTION_SCALE  # hind wheels 1 rad/s above the prior
    for _ in range(10):
        _, _, _, extras = env.step(actions)
    assert env.wheel_targets[:, 2:] - env.wheel_targets[:, :2] == pytest.approx(np.ones((2, 2)))
    # two sides at 1 (rad/s)^2 on flat ground, nothing on the slope: mean -1
    assert extras["log"]["/reward/wheel_split"] == pytest.approx(-1.0)
