"""The left-right mirror of the LLC's observations and actions (symmetry augmentation)."""

import numpy as np
import pytest
import torch
from tensordict import TensorDict

from policies.llc import layout
from policies.llc.training import symmetry
from policies.llc.training.env import LLCEnv
from policies.llc.training.recipe import LLCEnvConfig
from sim.world import standing_qpos


def _term(terms, name):
    start = 0
    for term, size in terms:
        if term == name:
            return slice(start, start + size)
        start += size
    raise KeyError(name)


@pytest.mark.parametrize("group, size", [("teacher", layout.TEACHER_OBS_DIM),
                                         ("student", layout.STUDENT_OBS_DIM),
                                         ("actions", layout.NUM_ACTIONS)])
def test_mirroring_twice_gives_back_the_original(group, size):
    x = torch.randn(5, size)
    assert torch.equal(symmetry.mirror(symmetry.mirror(x, group), group), x)


def test_mirror_by_hand():
    terms = layout.TEACHER_TERMS
    obs = torch.zeros(1, layout.TEACHER_OBS_DIM)
    obs[0, _term(terms, "command")] = torch.tensor([1.0, 0.3, 0.8])
    obs[0, _term(terms, "angular_velocity")] = torch.tensor([0.1, 0.2, 0.8])
    legs = _term(terms, "leg_joint_positions").start
    obs[0, legs + 0] = 0.2  # LF_HAA
    obs[0, legs + 4] = 0.5  # RF_HFE
    heights = _term(terms, "heights").start
    obs[0, heights + 1] = 0.05  # LF, inner ring (6 points), 60 deg
    out = symmetry.mirror(obs, "teacher")[0]
    assert out[_term(terms, "command")].tolist() == pytest.approx([1.0, -0.3, -0.8])
    assert out[_term(terms, "angular_velocity")].tolist() == pytest.approx([-0.1, 0.2, -0.8])
    assert out[legs + 3] == pytest.approx(-0.2)  # RF_HAA, flipped
    assert out[legs + 1] == pytest.approx(0.5)  # LF_HFE, same sign
    assert out[heights + 52 + 5] == pytest.approx(0.05)  # RF, inner ring, -60 deg
    assert out.abs().sum() == pytest.approx(1.0 + 0.3 + 0.8 + 0.1 + 0.2 + 0.8 + 0.2 + 0.5 + 0.05)
    actions = torch.arange(16, dtype=torch.float32)[None]
    mirrored = symmetry.mirror(actions, "actions")[0].tolist()
    assert mirrored[:6] == [-3.0, 4.0, 5.0, -0.0, 1.0, 2.0]  # LF <- RF, RF <- LF; HAA flips
    assert mirrored[12:] == [13.0, 12.0, 15.0, 14.0]


def test_augment_appends_the_mirrored_batch():
    obs = TensorDict({"teacher": torch.randn(3, layout.TEACHER_OBS_DIM),
                      "student": torch.randn(3, layout.STUDENT_OBS_DIM)}, batch_size=[3])
    out, actions = symmetry.augment(obs=obs, actions=torch.randn(3, 16))
    assert out.batch_size[0] == 6 and actions.shape == (6, 16)
    assert torch.equal(out["student"][3:], symmetry.mirror(obs["student"], "student"))


def test_mirrored_commands_give_mirrored_observations_in_the_simulator():
    # Two identical robots on flat ground, one driven at (0.8, 0.3, 0.6) with some action,
    # the other at the mirrored command with the mirrored action: the second sees the mirror
    # image of what the first sees. Sliding contacts drift apart slowly (MuJoCo's pyramidal
    # friction cones are not exactly mirror-symmetric), so the check is short; a wrong sign
    # is off by twice the value.
    torch.set_num_threads(1)
    env = LLCEnv(LLCEnvConfig(num_envs=2, num_threads=1))
    env.evaluate(np.zeros(2, int), np.zeros(2, int), np.array([[0.8, 0.3, 0.6],
                                                               [0.8, -0.3, -0.6]]))
    x, y = env.terrain.tile_center(np.array([0]), np.array([0]))[0]
    ground = env.terrain.height(np.array([[x, y]]))[0]
    env.qpos[:] = standing_qpos(env.model, env.index, x, y, 0.0, ground)
    env.friction[1] = env.friction[0]
    env.body_mass[1] = env.body_mass[0]
    for name in ("kp", "kd", "c1", "c2"):
        getattr(env.actuators, name)[1] = getattr(env.actuators, name)[0]
    env.latency[1] = env.latency[0]
    env.phase[1] = (env.phase[0] + 0.5) % 1.0  # the mirror swaps the trot's diagonal pairs
    env.batch.forward()
    actions = torch.zeros(2, layout.NUM_ACTIONS)
    actions[0, 0], actions[0, 12] = 0.2, 0.3  # LF_HAA out, LF wheel faster
    actions[1] = symmetry.mirror(actions[:1], "actions")[0]
    for _ in range(5):
        obs, *_ = env.step(actions)
    teacher = obs["teacher"]
    mirrored = symmetry.mirror(teacher[:1], "teacher")[0]
    for name, _ in layout.TEACHER_TERMS:
        part = _term(layout.TEACHER_TERMS, name)
        scale = teacher[1, part].abs().max().item()
        assert (mirrored[part] - teacher[1, part]).abs().max() <= 0.05 * scale + 5e-3, name
    # the robots do move: a mirror that got a sign wrong would differ by twice this
    assert teacher[0, _term(layout.TEACHER_TERMS, "angular_velocity")].abs().max() > 0.2


def test_the_teacher_trains_on_mirrored_batches():
    from rsl_rl.utils import resolve_callable

    from policies.llc.training.recipe import TeacherConfig
    from policies.llc.training.teacher import teacher_runner_cfg

    cfg = teacher_runner_cfg(TeacherConfig())["algorithm"]["symmetry_cfg"]
    assert cfg["use_data_augmentation"]
    assert resolve_callable(cfg["data_augmentation_func"]) is symmetry.augment
    off = TeacherConfig(symmetry_augmentation=False)
    assert teacher_runner_cfg(off)["algorithm"]["symmetry_cfg"] is None


def _mirror_batch(n: int):
    """An rsl-rl Symmetry with the LLC's augmentation, a teacher-sized actor and an augmented
    mini-batch of `n` samples (what PPO.update holds when it computes the mirror loss)."""
    from types import SimpleNamespace

    from rsl_rl.extensions import Symmetry
    from rsl_rl.models import MLPModel

    torch.manual_seed(0)
    obs = TensorDict({"teacher": torch.randn(n, layout.TEACHER_OBS_DIM)}, batch_size=[n])
    actor = MLPModel(obs, {"actor": ["teacher"]}, "actor", layout.NUM_ACTIONS,
                     hidden_dims=[64, 32], activation="elu")
    sym = Symmetry(env=None, data_augmentation_func=symmetry.augment,
                   use_data_augmentation=True)
    return sym, actor, SimpleNamespace(observations=symmetry.augment(obs=obs)[0])


def test_the_logged_mirror_error_is_rsl_rls_on_a_slice_without_autograd():
    n = symmetry.LOGGED_MIRROR_SAMPLES
    sym, actor, batch = _mirror_batch(3 * n)
    # rsl-rl's own value on the first n samples and their mirror images
    head = TensorDict({"teacher": torch.cat([batch.observations["teacher"][:n],
                                             batch.observations["teacher"][3 * n:4 * n]])},
                      batch_size=[2 * n])
    expected = sym.compute_loss(actor, type(batch)(observations=head), n)
    symmetry.log_mirror_error_cheaply(sym)
    cheap = sym.compute_loss(actor, batch, 3 * n)
    assert cheap.item() > 1e-4  # a random actor is not symmetric
    assert cheap.item() == pytest.approx(expected.item(), rel=1e-5)
    assert not cheap.requires_grad


def test_a_mirror_loss_that_trains_is_left_to_rsl_rl():
    sym, _, _ = _mirror_batch(8)
    sym.use_mirror_loss = True
    own = sym.compute_loss
    symmetry.log_mirror_error_cheaply(sym)
    assert sym.compute_loss == own
