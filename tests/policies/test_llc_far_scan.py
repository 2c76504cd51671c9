"""The LLC's far scan: heights on rings around the base out to 1.5 m, a policy's own option."""

import json
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from rsl_rl.models import RNNModel
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout, observe, symmetry
from policies.llc.config import LLCEnvConfig
from policies.llc.env import LLCEnv
from policies.llc.policy import LLCPolicy
from policies.llc.train import (
    StudentTrainConfig,
    TeacherTrainConfig,
    model_kwargs,
    student_architecture,
    train_student,
    train_teacher,
    with_overrides,
)
from policies.llc.widen import old_columns, widen_model, widen_student_training_state
from policies.observations import LLC_FAR_POINTS, llc_far_scan_offsets


def test_far_rings_reach_1p5m_around_the_base_and_only_far_policies_have_them():
    rings = llc_far_scan_offsets()
    assert rings.shape == (72, 2) and LLC_FAR_POINTS == 72
    radii = np.linalg.norm(rings, axis=1)
    np.testing.assert_allclose(radii[:20], 0.9)
    np.testing.assert_allclose(radii[-28:], 1.5)
    np.testing.assert_allclose(rings[20], [1.2, 0.0])  # the middle ring starts straight ahead
    np.testing.assert_allclose(rings[21], 1.2 * np.array([np.cos(np.pi / 12),
                                                          np.sin(np.pi / 12)]))  # 15 deg on
    assert layout.obs_dim("teacher", True) == layout.TEACHER_OBS_DIM + 72
    assert layout.obs_dim("student", True) == layout.STUDENT_OBS_DIM + 72
    far = layout.layout_signature(0.5, far_scan=True)
    assert far["teacher_terms"][-1] == ["far_heights", 72]
    assert far["height_scan"]["llc_far_ring_radii"] == [0.9, 1.2, 1.5]
    assert layout.far_scan_of(far) and layout.expected_signature(far) == far
    # the committed pair predates it: its layout (and so its file) is unchanged
    committed = load_checkpoint(CHECKPOINT_DIR / "llc_student.pt", layout.expected_signature)
    assert not layout.far_scan_of(committed["layout"])
    assert "llc_far_ring_radii" not in committed["layout"]["height_scan"]
    assert not LLCPolicy.load("llc").far_scan


def test_far_heights_by_hand():
    # base 0.66 m over the ground at (2, 1), facing +y; a 0.3 m step up starts 1 m ahead
    # (y > 2) and a 2 m pit lies behind (y < -0.2): heights are base z - ground - 0.56
    rl = SimpleNamespace(index=SimpleNamespace(base_qpos_adr=0))
    qpos = np.array([[2.0, 1.0, 0.66, 1.0, 0.0, 0.0, 0.0]])

    def ground(xy):
        return np.where(xy[..., 1] > 2.0, 0.3, np.where(xy[..., 1] < -0.2, -2.0, 0.0))

    h = observe.far_height_scan(qpos, rl, np.array([np.pi / 2]), ground)[0]
    assert h.shape == (72,)
    assert h[0] == pytest.approx(0.10)  # 0.9 m ahead: short of the step
    assert h[20] == pytest.approx(-0.20)  # 1.2 m ahead: on it
    assert h[44] == pytest.approx(-0.20)  # 1.5 m ahead
    assert h[44 + 14] == pytest.approx(1.0)  # 1.5 m behind, over the pit: clipped at 1 m
    assert h[20 + 6] == pytest.approx(0.10)  # 1.2 m to the left, on the ground


def test_the_far_rings_mirror_to_minus_the_angle():
    size = layout.obs_dim("teacher", True)
    x = torch.randn(3, size)
    assert torch.equal(symmetry.mirror(symmetry.mirror(x, "teacher"), "teacher"), x)
    far = size - 72
    one = torch.zeros(1, size)
    one[0, far + 20 + 3] = 1.0  # middle ring (24 points), 45 deg to the left
    out = symmetry.mirror(one, "teacher")[0]
    assert out[far + 20 + 21] == 1.0 and out.abs().sum() == 1.0  # 45 deg to the right
    student = torch.randn(2, layout.obs_dim("student", True))
    assert torch.equal(symmetry.mirror(symmetry.mirror(student, "student"), "student"), student)


def test_an_env_with_the_far_scan_sees_flat_ground_around_a_standing_robot():
    torch.set_num_threads(1)
    env = LLCEnv(LLCEnvConfig(num_envs=4, num_threads=1, far_scan=True))
    env.evaluate(np.zeros(4, int), np.zeros(4, int), np.zeros((4, 3)), seed=0)
    for _ in range(25):
        obs, *_ = env.step(torch.zeros(4, layout.NUM_ACTIONS))
    assert obs["teacher"].shape == (4, layout.obs_dim("teacher", True))
    assert obs["student"].shape == (4, layout.obs_dim("student", True))
    teacher_far, student_far = obs["teacher"][:, -72:], obs["student"][:, -72:]
    assert teacher_far.abs().max() < 0.1  # the base ~0.56 m over flat ground
    # the student's are noisy (2 cm a sample, 2 cm for the whole scan)
    assert 0.005 < (student_far - teacher_far).std() < 0.06


def _student(obs_dim: int) -> RNNModel:
    arch = {**student_architecture(StudentTrainConfig()), "hidden_dims": [8],
            "rnn_hidden_dim": 8}
    obs = TensorDict({"student": torch.zeros(1, obs_dim)}, batch_size=[1])
    return RNNModel(obs, {"policy": ["student"]}, "policy", 4, **model_kwargs(arch))


def test_a_widened_student_acts_as_before_and_its_far_inputs_are_scaled_like_the_heights():
    old_terms = [("command", 3), ("heights", 4)]
    new_terms = [*old_terms, ("far_heights", 2)]
    torch.manual_seed(0)
    old = _student(7)
    old.update_normalization(TensorDict({"student": torch.randn(64, 7) * 0.1 - 0.02},
                                        batch_size=[64]))
    columns, width = old_columns(old_terms, new_terms)
    state = {"student_state_dict": old.state_dict(), "teacher_state_dict": old.state_dict(),
             "optimizer_state_dict": {"state": {}, "param_groups": []}, "iter": 3}
    wide = widen_student_training_state(state, old_terms, new_terms, old_terms, new_terms)
    new = _student(width)
    new.load_state_dict(wide["student_state_dict"])
    stats = old.state_dict()
    for key in ("obs_normalizer._mean", "obs_normalizer._var"):
        expected = stats[key][0, 3:7].mean()
        assert torch.allclose(new.state_dict()[key][0, 7:], expected.expand(2))
    assert torch.allclose(new.state_dict()["obs_normalizer._std"][0, 7:],
                          stats["obs_normalizer._var"][0, 3:7].mean().sqrt().expand(2))
    assert new.state_dict()["rnn.rnn.weight_ih_l0"][:, 7:].abs().max() == 0.0
    old.eval(), new.eval()
    x = torch.randn(5, 7)
    with torch.no_grad():  # two steps: the GRU's memory carries over as before
        for _ in range(2):
            expected = old(TensorDict({"student": x}, batch_size=[5]))
            got = new(TensorDict({"student": torch.cat([x, 5 * torch.randn(5, 2)], 1)},
                                 batch_size=[5]))
    assert torch.allclose(got, expected, atol=1e-5)
    # the teacher's widened the same way; a model without the far term is left as it was
    assert widen_model(stats, *old_columns(old_terms, old_terms), old_terms,
                       old_terms)["obs_normalizer._mean"].shape == (1, 7)


@pytest.mark.slow
def test_a_teacher_and_its_student_widen_into_the_far_scan(tmp_path):
    torch.set_num_threads(1)
    cfg = with_overrides(replace(TeacherTrainConfig(), iterations=1, save_interval=1,
                                 num_steps_per_env=4), num_envs=8, num_threads=1)
    plain = tmp_path / "plain" / "llc_teacher.pt"
    train_teacher(cfg, tmp_path / "plain_run", plain)
    student_cfg = with_overrides(replace(StudentTrainConfig(), iterations=1, save_interval=1,
                                         num_steps_per_env=4, gradient_length=4,
                                         teacher_checkpoint=str(plain)),
                                 num_envs=8, num_threads=1)
    plain_student = tmp_path / "plain" / "llc_student.pt"
    train_student(student_cfg, tmp_path / "plain_student_run", plain_student)

    far = tmp_path / "far" / "llc_teacher.pt"
    train_teacher(with_overrides(replace(cfg, iterations=2), far_scan=True),
                  tmp_path / "far_run", far, new_stage_from=plain)
    assert LLCPolicy(far).far_scan and LLCPolicy(far).obs_dim == layout.obs_dim("teacher", True)
    # a stage from it keeps the scan or is refused
    with pytest.raises(CheckpointError, match="observes the far scan"):
        train_teacher(replace(cfg, iterations=3), tmp_path / "r", tmp_path / "t.pt",
                      new_stage_from=far)
    # the plain student widens into its far teacher's layout, from its training state ...
    far_student = tmp_path / "far" / "llc_student.pt"
    summary = train_student(replace(student_cfg, iterations=2, teacher_checkpoint=str(far)),
                            tmp_path / "far_student_run", far_student,
                            new_stage_from=plain_student)
    assert summary["iterations"] == 2
    meta = json.loads(far_student.with_suffix(".json").read_text())
    assert layout.far_scan_of(meta["layout"])
    policy = LLCPolicy(far_student)
    assert policy.act(np.zeros((1, layout.obs_dim("student", True)))).shape == (1, 16)
    # ... and from its weights alone
    (tmp_path / "plain" / "llc_student_training_state.pt").unlink()
    train_student(replace(student_cfg, iterations=2, teacher_checkpoint=str(far)),
                  tmp_path / "far_student_run2", tmp_path / "s2.pt",
                  new_stage_from=plain_student)
    # a far student does not learn from a plain teacher
    with pytest.raises(CheckpointError, match="its teacher does not"):
        train_student(replace(student_cfg, iterations=3), tmp_path / "r2", tmp_path / "s3.pt",
                      new_stage_from=far_student)
