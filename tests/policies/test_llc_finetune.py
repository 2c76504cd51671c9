"""The PPO stage of the distilled student (`citynav train llc-finetune`): its first state is
the student and the teacher's critic exactly, it trains, resumes and exports a student."""

import json
from dataclasses import replace

import numpy as np
import pytest
import torch

from policies.checkpoints import CheckpointError, load_checkpoint
from policies.llc import layout
from policies.llc.finetune import FinetuneConfig, finetune_student
from policies.llc.policy import LLCPolicy
from policies.llc.told import tell_joint_friction
from policies.llc.train import (
    StudentTrainConfig,
    TeacherTrainConfig,
    train_student,
    train_teacher,
    training_state_path,
    with_overrides,
)

TINY = {"num_envs": 8, "num_threads": 1}


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    """A teacher (PPO, with its training state) and its student, one iteration each."""
    root = tmp_path_factory.mktemp("pair")
    teacher = root / "llc_teacher.pt"
    train_teacher(with_overrides(replace(TeacherTrainConfig(), iterations=1, save_interval=1,
                                         num_steps_per_env=4), **TINY),
                  root / "teacher_run", teacher)
    student = root / "llc_student.pt"
    train_student(with_overrides(replace(StudentTrainConfig(), iterations=1, save_interval=1,
                                         num_steps_per_env=4, gradient_length=4,
                                         teacher_checkpoint=str(teacher)), **TINY),
                  root / "student_run", student)
    return teacher, student


def tiny(teacher, **changes) -> FinetuneConfig:
    # PPO rollouts of 6 steps, the pair's of 4: env-steps are counted at each stage's own rate
    return with_overrides(replace(FinetuneConfig(), save_interval=1, num_steps_per_env=6,
                                  critic_teacher_checkpoint=str(teacher), **changes), **TINY)


@pytest.mark.slow
def test_the_stage_starts_from_the_student_and_the_teachers_critic(pair, tmp_path):
    teacher, student = pair
    out = tmp_path / "out" / "llc_student.pt"
    # at a learning rate of zero (the adaptive schedule scales it, so it stays zero) the
    # weights come out as they went in, but for the held std and the running normalizers
    summary = finetune_student(tiny(teacher, iterations=3, learning_rate=0.0, std_scale=0.5),
                               student, tmp_path / "run", out)
    assert summary["iterations"] == 3  # one of the student's, two of PPO
    went_in = load_checkpoint(student, layout.expected_signature)["state_dict"]
    came_out = load_checkpoint(out, layout.expected_signature)["state_dict"]
    assert came_out.keys() == went_in.keys()
    for name, value in went_in.items():
        if "normalizer" not in name and name != "distribution.std_param":
            assert torch.equal(came_out[name], value), name
    teacher_weights = load_checkpoint(teacher, layout.expected_signature)["state_dict"]
    assert torch.allclose(came_out["distribution.std_param"],
                          0.5 * teacher_weights["distribution.std_param"])
    assert came_out["obs_normalizer.count"] == went_in["obs_normalizer.count"] + 2 * 6 * 8
    critic = torch.load(training_state_path(teacher), weights_only=True)["critic_state_dict"]
    state = torch.load(training_state_path(out), weights_only=False)
    for name, value in critic.items():
        if "normalizer" not in name:
            assert torch.equal(state["critic_state_dict"][name], value), name
    meta = json.loads(out.with_suffix(".json").read_text())
    assert meta["kind"] == "llc_student" and meta["finetuned_from"] == str(student)
    assert meta["critic_teacher"] == str(teacher) and meta["env_steps"] == 1 * 4 * 8 + 2 * 6 * 8
    assert [x["iterations"] for x in meta["earlier_stages"]] == [1]
    policy = LLCPolicy(out)
    assert policy.is_recurrent and policy.group == "student"
    actions = policy.act(np.zeros((1, layout.STUDENT_OBS_DIM)))
    assert actions.shape == (1, 16) and np.isfinite(actions).all()


@pytest.mark.slow
def test_the_stage_trains_and_resumes(pair, tmp_path):
    teacher, student = pair
    out, run = tmp_path / "out" / "llc_student.pt", tmp_path / "run"
    finetune_student(tiny(teacher, iterations=2, learning_rate=1e-3), student, run, out)
    first = load_checkpoint(out, layout.expected_signature)["state_dict"]
    went_in = load_checkpoint(student, layout.expected_signature)["state_dict"]
    assert not torch.equal(first["mlp.4.weight"], went_in["mlp.4.weight"])
    # a second sitting goes on from the run folder, not from the student again
    assert finetune_student(tiny(teacher, iterations=3, learning_rate=1e-3), student, run,
                            out)["iterations"] == 3
    sittings = json.loads(out.with_suffix(".json").read_text())["sittings"]
    assert [x["start_iteration"] for x in sittings] == [1, 2]


@pytest.mark.slow
def test_a_critic_teacher_without_a_training_state_is_refused(pair, tmp_path):
    teacher, student = pair
    told = tmp_path / "told.pt"
    tell_joint_friction(teacher, 0.15, 0.45, told)
    with pytest.raises(CheckpointError, match=r"told.pt: its critic is in "
                                              r"told_training_state.pt, which is not beside it"):
        finetune_student(tiny(told, iterations=2), student, tmp_path / "run",
                         tmp_path / "out.pt")
    with pytest.raises(CheckpointError, match="starts from a student checkpoint"):
        finetune_student(tiny(teacher, iterations=2), teacher, tmp_path / "run",
                         tmp_path / "out.pt")
