"""Teacher-driven robots in the student's DAgger rollouts (training/distillation.py)."""

import pytest
import torch
from rsl_rl.models import MLPModel
from rsl_rl.storage import RolloutStorage
from tensordict import TensorDict

from policies.llc.training.distillation import StudentDistillation


def _pair(robots: int, share: float) -> StudentDistillation:
    # a student whose output is 1 and a teacher whose output is -1 on every observation,
    # with a std of 1e-6, so that the sampled actions read 1 and -1 to 1e-3
    obs = TensorDict({"x": torch.zeros(robots, 1)}, batch_size=[robots])
    models = [MLPModel(obs, {"policy": ["x"]}, "policy", 1, hidden_dims=[4],
                       distribution_cfg={"class_name": "GaussianDistribution", "init_std": 1e-6,
                                         "learn_std": False}) for _ in range(2)]
    for model, value in zip(models, (1.0, -1.0), strict=True):
        with torch.no_grad():
            for p in model.mlp.parameters():
                p.zero_()
            model.mlp[-1].bias.fill_(value)
    storage = RolloutStorage("distillation", robots, 2, obs, (1,))
    return StudentDistillation(*models, storage, teacher_driven_share=share, gradient_length=2)


def test_a_share_of_the_robots_steps_with_the_teachers_actions():
    alg = _pair(4, 0.5)
    obs = TensorDict({"x": torch.zeros(4, 1)}, batch_size=[4])
    stepped = alg.act(obs)
    # robots 0 and 1 (half of four) step with the teacher's -1, the others with the student's 1
    assert stepped[:, 0].tolist() == pytest.approx([-1.0, -1.0, 1.0, 1.0], abs=1e-3)
    # every robot's state is still labelled by the teacher and acted on by the student
    assert alg.transition.actions[:, 0].tolist() == pytest.approx([1.0] * 4, abs=1e-3)
    assert alg.transition.privileged_actions[:, 0].tolist() == [-1.0] * 4


def test_without_a_share_the_student_drives_every_robot():
    alg = _pair(4, 0.0)
    stepped = alg.act(TensorDict({"x": torch.zeros(4, 1)}, batch_size=[4]))
    assert stepped[:, 0].tolist() == pytest.approx([1.0] * 4, abs=1e-3)
