"""The identified LLC response (policies/hlc/training/response.py) against hand-computed
step responses, braking, saturation, the pose integrator and the LLC-hash refusal."""

import json
import math

import numpy as np
import pytest

from policies.checkpoints import CheckpointError
from policies.hlc.training.identify import RecordingConfig, ScriptedCommands
from policies.hlc.training.response import (
    NAMES,
    RESPONSE_PATH,
    AxisResponse,
    LLCResponse,
    fit_axis,
    integrate_pose,
    llc_sha256,
    simulate_axis,
)

STEP = AxisResponse(delay_steps=2, tau_s=0.2, accel_up=2.0, accel_down=0.5, lower=-1.0,
                    upper=1.5)
FAST = AxisResponse(delay_steps=0, tau_s=0.2, accel_up=2.0, accel_down=0.5, lower=-1.0,
                    upper=1.5)


def response(axis: AxisResponse, n: int = 1, rough: AxisResponse | None = None) -> LLCResponse:
    """The same response on every axis; `rough` for class 1 (default: the same)."""
    rough = rough or axis
    return LLCResponse({"flat": (axis,) * 3, "rough": (rough,) * 3}, n)


def run(r: LLCResponse, command, calls: int, cls: int = 0) -> np.ndarray:
    """(calls, n, 3) velocities under a constant command."""
    n = r.num_robots
    c = np.tile(np.asarray(command, float), (n, 1))
    return np.array([r.step(c, np.full(n, cls)).copy() for _ in range(calls)])


def test_unit_step_from_rest_by_hand():
    # alpha = 1 - exp(-0.02 / 0.2) = 0.0951626; the acceleration limit is 2 * 0.02 = 0.04 per
    # call. Calls 0 and 1 see the delayed (zero) command. From call 2 the lag asks for more
    # than 0.04 while 0.0951626 (1 - v) > 0.04, i.e. v < 0.5797: a ramp of 0.04 per call,
    # v = 0.04 (k - 1) up to 0.56 at call 15; call 16 asks 0.0951626 * 0.44 = 0.0419 -> 0.60;
    # from there on the lag alone: 1 - v shrinks by exp(-0.1) a call, v = 1 - 0.4 e^-(k-16)/10.
    v = run(response(STEP), [1.0, 0.0, 0.0], 27)[:, 0, 0]
    assert v[0] == 0.0 and v[1] == 0.0
    assert v[2] == pytest.approx(0.04)
    assert v[9] == pytest.approx(0.32)  # 0.2 s after the command
    assert v[15] == pytest.approx(0.56)
    assert v[16] == pytest.approx(0.60)
    assert v[17] == pytest.approx(1 - 0.4 * math.exp(-0.1))  # 0.638065
    assert v[26] == pytest.approx(1 - 0.4 * math.exp(-1.0))  # 0.852848, 0.54 s


def test_braking_limit_is_slower_than_accelerating():
    # From 1 m/s to a zero command: the lag asks 0.0951626 v, the limit gives 0.5 * 0.02 =
    # 0.01 a call while v > 0.105, so 50 calls (1 s) take off exactly 0.5 m/s.
    r = response(FAST)
    r.reset(velocity=np.array([[1.0, 0.0, 0.0]]))
    v = run(r, [0.0, 0.0, 0.0], 50)[:, 0, 0]
    assert v[0] == pytest.approx(0.99)
    assert v[-1] == pytest.approx(0.5)
    # ... while from rest to 1 m/s, 10 calls already give 10 x 0.04 = 0.4 m/s
    r.reset()
    assert run(r, [1.0, 0.0, 0.0], 10)[-1, 0, 0] == pytest.approx(0.4)


def test_reversal_brakes_before_it_accelerates():
    # At +0.5 m/s commanded -1: the first calls brake at 0.01 a call (v * dv < 0), never more
    r = response(FAST)
    r.reset(velocity=np.array([[0.5, 0.0, 0.0]]))
    v = run(r, [-1.0, 0.0, 0.0], 20)[:, 0, 0]
    assert np.diff(v) == pytest.approx(np.full(19, -0.01))


def test_saturation_and_gain():
    r = response(FAST)
    v = run(r, [3.0, 2.0, -2.0], 500)
    assert v[-1, 0] == pytest.approx([1.5, 1.5, -1.0])  # clipped to [lower, upper]
    assert v[:, 0, 0].max() <= 1.5
    half = response(AxisResponse(0, 0.2, 2.0, 0.5, -1.0, 1.5, gain=0.9))
    assert run(half, [1.0, 0.0, 0.0], 500)[-1, 0, 0] == pytest.approx(0.9)


def test_terrain_class_picks_each_robots_parameters():
    # robot 0 on flat (delay 2), robot 1 on rough (delay 0): after one call only the rough
    # one moves, by the limit 0.04
    r = response(STEP, n=2, rough=FAST)
    v = r.step(np.tile([1.0, 0.0, 0.0], (2, 1)), np.array([0, 1]))
    assert v[:, 0] == pytest.approx([0.0, 0.04])


def test_reset_with_pending_commands():
    # delay 2: a command given one call before the reset state is felt at the first call
    # after it (given 2 calls ago then)
    r = response(STEP)
    r.reset(velocity=np.zeros((1, 3)), past_commands=np.array([[[1.0, 0.0, 0.0]]]))
    v = r.step(np.zeros((1, 3)), np.zeros(1))
    assert v[0, 0] == pytest.approx(0.04)


def test_fit_simulation_matches_step():
    rng = np.random.default_rng(0)
    script = ScriptedCommands(RecordingConfig(), 4, rng)
    script.restart()
    commands = np.array([script.next() for _ in range(200)])[..., 0]
    start = np.zeros((200, 4), bool)
    start[0] = True
    p = {k: np.array([float(getattr(STEP, k))]) for k in NAMES}
    simulated = simulate_axis(commands, start, p)[0]
    r = response(STEP, n=4)
    stepped = np.array([r.step(np.stack([c, c, c], 1), np.zeros(4, int))[:, 0].copy()
                        for c in commands])
    np.testing.assert_allclose(simulated, stepped, atol=1e-12)


def test_fit_recovers_known_parameters():
    rng = np.random.default_rng(1)
    script = ScriptedCommands(RecordingConfig(), 16, rng)
    script.restart()
    commands = np.array([script.next() for _ in range(400)])[..., 0]
    start = np.zeros((400, 16), bool)
    start[0] = True
    truth = AxisResponse(3, 0.25, 2.5, 4.0, -0.8, 1.6, gain=0.95)
    p = {k: np.array([float(getattr(truth, k))]) for k in NAMES}
    velocity = simulate_axis(commands, start, p)[0] + rng.normal(0, 0.05, (400, 16))
    grid = {"tau_s": (0.15, (0.01, 1.0)), "accel_up": (2.0, (0.2, 10.0)),
            "accel_down": (2.0, (0.2, 10.0)), "lower": (-1.0, (-1.0, -0.4)),
            "upper": (2.0, (1.0, 2.0)), "gain": (1.0, (0.7, 1.2))}
    fit, rmse = fit_axis(commands, velocity, np.ones((400, 16), bool), start, grid)
    assert fit.delay_steps == 3
    assert fit.tau_s == pytest.approx(0.25, abs=0.05)
    assert fit.upper == pytest.approx(1.6, abs=0.1)
    assert rmse == pytest.approx(0.05, abs=0.005)  # down to the noise


def test_pose_integration_of_a_constant_twist():
    # 1 m/s with 90 deg/s for 1 s: a quarter circle of radius 2 / pi, from (1, 2) heading +y:
    # the centre lies at (1 - 2/pi, 2), the end at (1 - 2/pi, 2 + 2/pi) heading -x
    pose = np.array([[1.0, 2.0, math.pi / 2]])
    for _ in range(50):
        pose = integrate_pose(pose, np.array([[1.0, 0.0, math.pi / 2]]), 0.02)
    radius = 2 / math.pi
    assert pose[0, :2] == pytest.approx([1 - radius, 2 + radius])
    assert abs(pose[0, 2]) == pytest.approx(math.pi)
    # one step of 1 s lands on the same arc (exact integration)
    once = integrate_pose(np.array([[1.0, 2.0, math.pi / 2]]),
                          np.array([[1.0, 0.0, math.pi / 2]]), 1.0)
    assert once[0, :2] == pytest.approx(pose[0, :2])
    # sideways at 0.5 m/s for 2 s, heading +y: 1 m toward -x
    side = integrate_pose(np.array([[0.0, 0.0, math.pi / 2]]), np.array([[0.0, 0.5, 0.0]]), 2.0)
    assert side[0] == pytest.approx([-1.0, 0.0, math.pi / 2])


def test_committed_response_loads_for_the_committed_llc():
    r = LLCResponse.load(num_robots=3)
    assert r.metadata["llc_sha256"] == llc_sha256()
    assert r.step(np.zeros((3, 3)), np.array([0, 1, 0])).shape == (3, 3)


def test_load_refuses_another_llcs_response(tmp_path):
    data = json.loads(RESPONSE_PATH.read_text())
    data["llc_sha256"] = "0" * 64
    path = tmp_path / "llc_response.json"
    path.write_text(json.dumps(data))
    with pytest.raises(CheckpointError, match="sha256 0000"):
        LLCResponse.load(path)
