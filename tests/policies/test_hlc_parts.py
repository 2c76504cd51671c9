"""HLC parts against hand-worked values: anchor pursuit, the Beta head, rewards, the
observation (shapes, position buffer), and the surrogate's motion and failures."""

import math

import numpy as np
import pytest
import torch

from app.autonomy.anchor_pursuit import AnchorPursuit
from app.autonomy.routing import Route
from policies.hlc import layout as L
from policies.hlc.distribution import BoundedBeta, mean_concentration
from policies.hlc.observation import HLCObserver
from policies.hlc.training import rewards
from policies.hlc.training.navigation_env import NavigationEnv, TaskConfig
from policies.hlc.training.response import AxisResponse, LLCResponse
from policies.hlc.training.surrogate_env import SurrogateMotion
from policies.hlc.training.waypoints import PathTracker, corners
from sim.wfc_world import GeneratedWorld, from_text

L_PATH = np.array([[0, 0], [2, 0], [4, 0], [6, 0], [6, 2], [6, 4], [6, 6.0]])


def test_corners_drop_collinear_nodes():
    assert corners(L_PATH).tolist() == [[0, 0], [6, 0], [6, 6]]


def test_anchor_pursuit_hand_cases():
    t = PathTracker(1)
    t.set_paths([0], [L_PATH], np.array([3.0]), np.array([[0.0, 0.0]]))
    # at the start the first anchor is passed; the corner is 6 m away: 3 m and 6 m along
    wp1, wp2 = t.update(np.array([[0.0, 0.0]]))
    assert wp1.tolist() == [[3.0, 0.0]] and wp2.tolist() == [[6.0, 0.0]]
    # 2.5 m from the corner: it is WP1, and WP2 lies 3 m beyond it on the next segment
    wp1, wp2 = t.update(np.array([[3.5, 0.0]]))
    assert wp1.tolist() == [[6.0, 0.0]] and wp2.tolist() == [[6.0, 3.0]]
    # the corner reached (within 1 m): the last anchor is 6.02 m away, WP1 3 m up the segment
    wp1, wp2 = t.update(np.array([[5.5, 0.0]]))
    assert wp1.tolist() == [[6.0, 3.0]] and wp2.tolist() == [[6.0, 6.0]]
    # near the end both are the goal
    wp1, wp2 = t.update(np.array([[6.0, 4.5]]))
    assert wp1.tolist() == [[6.0, 6.0]] and wp2.tolist() == [[6.0, 6.0]]


def test_anchor_pursuit_agrees_with_the_mission_runners():
    rng = np.random.default_rng(3)
    path = corners(np.cumsum(rng.uniform(-4, 4, (6, 2)), axis=0))
    k = len(path) - 1
    route = Route(nodes=tuple(range(k + 1)), edges=tuple(range(k)),
                  points=tuple(map(tuple, path)), edge_lengths=(1.0,) * k,
                  edge_costs=(1.0,) * k, edge_unit_times=(1.0,) * k)
    app = AnchorPursuit(route, lookahead=3.0, start=tuple(path[0]))
    mine = PathTracker(1)
    mine.set_paths([0], [path], np.array([3.0]), path[:1])
    for p in np.linspace(path[0], path[-1], 40) + rng.normal(0, 0.5, (40, 2)):
        expected, _ = app.update(tuple(p))
        wp1, wp2 = mine.update(p[None])
        assert np.allclose(wp1[0], expected.wp1) and np.allclose(wp2[0], expected.wp2)


def test_beta_mean_and_concentration():
    raw = torch.zeros(1, 2, 3)
    mean, k = mean_concentration(raw)
    assert torch.allclose(mean, torch.full((1, 3), 0.5)) and torch.allclose(k, torch.full(
        (1, 3), 31.0))
    d = BoundedBeta(3)
    # the middle of v_x [-1, 2], v_y [-0.75, 0.75], omega_z [-1.25, 1.25]
    assert d.deterministic_output(raw).tolist() == [[0.5, 0.0, 0.0]]
    d.update(raw)
    a, b = d.params
    assert torch.allclose(a, torch.full((1, 3), 15.5)) and torch.allclose(b, a)
    x = torch.tensor([[1.25, 0.375, -0.625]])  # unit values 0.75, 0.75, 0.25
    expected = sum(torch.distributions.Beta(15.5, 15.5).log_prob(torch.tensor(u)).item()
                   - math.log(s) for u, s in ((0.75, 3.0), (0.75, 1.5), (0.25, 2.5)))
    assert d.log_prob(x).item() == pytest.approx(expected, rel=1e-5)


def test_beta_samples_stay_in_bounds_at_any_output():
    d = BoundedBeta(3)
    d.update(torch.randn(4096, 2, 3) * 20)
    s = d.sample()
    assert (s >= torch.tensor(L.ACTION_LOW, dtype=torch.float32)).all()
    assert (s <= torch.tensor(L.ACTION_HIGH, dtype=torch.float32)).all()


def test_reward_terms_by_hand():
    xy, wp1 = np.array([[0.0, 0.0], [5.0, 5.0]]), np.array([[3.0, 4.0], [5.5, 5.0]])
    v = np.array([[0.6, 0.0], [0.3, 0.4]])
    assert rewards.goal(xy, wp1).tolist() == [0.0, 1.0]
    # robot 0 is 5 m away heading (0.6, 0): 0.6 * 3/5 = 0.36 toward WP1, over 0.5
    assert rewards.dense(xy, wp1, v) == pytest.approx([0.72, 1.0])
    # stability: exp(-2 * 0.25) at WP1 only
    assert rewards.stability(xy, wp1, v) == pytest.approx([0.0, math.exp(-0.5)])
    buf = np.array([[[0.5, 0.0], [3.0, 0.0]], [[5.0, 5.2], [0.0, 0.0]]])
    visits = np.array([[4.0, 7.0], [9.0, 1.0]])
    valid = np.array([[True, True], [True, False]])
    # robot 0: only the entry 0.5 m away is within 1 m; robot 1 is at WP1: no cost
    assert rewards.exploration(xy, wp1, buf, visits, valid).tolist() == [-4.0, 0.0]
    assert rewards.termination(np.array([True, False])).tolist() == [1.0, 0.0]


def test_observation_shapes_memory_and_waypoints():
    obs = HLCObserver(2)
    obs.reset([0, 1], np.zeros((2, 2)))
    scan = np.full((2, L.SCAN_POINTS), np.nan)
    yaw = np.array([0.0, np.pi / 2])
    for x in (0.0, 0.3, 0.6, 0.7):  # entries at 0 and 0.6; steps at 0 and 0.3 visit 0
        td = obs.observe(scan, np.array([[x, 0.0], [x, 0.0]]), yaw, np.array([[10.0, 0.0]] * 2),
                         np.array([[30.0, 0.0]] * 2))
    for group, size in L.GROUP_SIZES.items():
        assert td[group].shape == (2, size) and torch.isfinite(td[group]).all()
    memory = td["memory"][0].reshape(L.MEMORY_SIZE, L.MEMORY_FEATURES)
    # newest first, robot frame at x = 0.7: (-0.1, 0) visited twice, (-0.7, 0) twice
    assert memory[0].tolist() == pytest.approx([-0.1, 0.0, 0.2, 1.0])
    assert memory[1].tolist() == pytest.approx([-0.7, 0.0, 0.2, 1.0])
    assert memory[2:].abs().sum() == 0
    # WP1 9.3 m ahead; robot 1 faces +y, so it is 9.3 m to its right; WP2 at 20 m (capped)
    state = td["state"].numpy()
    assert state[0, :6] == pytest.approx([9.3, 0.0, 9.3, 20.0, 0.0, 20.0], abs=1e-5)
    assert state[1, :3] == pytest.approx([0.0, -9.3, 9.3], abs=1e-5)


OPEN = "\n".join(["######"] + ["#....#"] * 4 + ["######"])


def open_env(response: LLCResponse, n: int = 1) -> NavigationEnv:
    world = GeneratedWorld.from_tiles(from_text(OPEN))
    cfg = TaskConfig(num_envs=n, max_boxes=0, world_pool=1, scan_noise_m=0.0)
    return NavigationEnv(cfg, SurrogateMotion(n, response), [world])


def ramp_response() -> LLCResponse:
    """No delay, an instant lag, acceleration limited to 1 m/s^2 (0.02 m/s per LLC step)."""
    axis = AxisResponse(0, 1e-9, 1.0, 1.0, -2.0, 2.0)
    return LLCResponse({c: (axis, axis, axis) for c in ("flat", "rough")})


def test_surrogate_step_response_by_hand():
    env = open_env(ramp_response())
    start = np.array([[4.0, 3.0, 0.0]])
    env.evaluate([0], start, np.array([[8.0, 3.0]]))
    for _ in range(10):
        env.step(torch.tensor([[1.0, 0.0, 0.0]]))
    # v = 0.02 k after LLC step k: in 1 s sum(0.02 k * 0.02, k = 1..50) = 0.51 m
    assert env.xy[0] == pytest.approx([4.51, 3.0], abs=1e-9)
    assert env.velocity[0, 0] == pytest.approx(1.0)


def test_surrogate_fails_at_a_wall():
    env = open_env(ramp_response())
    # the floor spans x in [2, 10] (walls in the outer tiles of the 6 x 6 map)
    env.evaluate([0], np.array([[6.0, 3.0, 0.0]]), np.array([[9.0, 3.0]]))
    for _ in range(40):
        _, _, done, _ = env.step(torch.tensor([[2.0, 0.0, 0.0]]))
        if done[0]:
            break
    # the footprint's front (0.45 m ahead of the base) has met the wall's face at x = 10 m,
    # within the last 0.1 s step (at most 0.2 m at 2 m/s)
    assert done[0]
    assert 10.0 - 0.45 <= env.xy[0, 0] <= 10.0 - 0.45 + 0.2
