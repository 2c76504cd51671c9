"""Checkpoints (round trip, refusal of a mismatched layout) and the recipe's pipelines run
end to end on tiny stages of their own (a few iterations of 8 robots)."""

import json
from dataclasses import replace

import numpy as np
import pytest
import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.policy import LLCPolicy, model_kwargs
from policies.llc.training.pipeline import StageError, run_pipeline
from policies.llc.training.recipe import (
    Stage,
    TeacherConfig,
    TellConfig,
    student_config,
    teacher_config,
)
from policies.llc.training.runs import set_aside_earlier_run, training_state_path
from policies.llc.training.teacher import start_at_prior, teacher_architecture


def test_checkpoint_round_trip_and_layout_refusal(tmp_path):
    weights = {"w": torch.arange(6.0).reshape(2, 3)}
    path = tmp_path / "p.pt"
    save_checkpoint(path, weights, {"class": "X"}, {"a": [1, 2], "b": 0.5}, {"kind": "test"})
    loaded = load_checkpoint(path, {"a": [1, 2], "b": 0.5})
    assert torch.equal(loaded["state_dict"]["w"], weights["w"])
    meta = json.loads(path.with_suffix(".json").read_text())
    assert meta["kind"] == "test" and meta["layout"] == {"a": [1, 2], "b": 0.5}
    with pytest.raises(CheckpointError, match=r"another observation/action layout: a\.1"):
        load_checkpoint(path, {"a": [1, 3], "b": 0.5})
    with pytest.raises(CheckpointError, match="c only in the code"):
        load_checkpoint(path, {"a": [1, 2], "b": 0.5, "c": 1})
    with pytest.raises(CheckpointError, match="not found"):
        load_checkpoint(tmp_path / "none.pt", {})
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="junk.pt: not a readable checkpoint"):
        load_checkpoint(tmp_path / "junk.pt", {})


def _tiny(cfg):
    """A stage config cut to 8 robots and 4-step rollouts, exported every iteration."""
    return replace(cfg, save_interval=1, num_steps_per_env=4,
                   **({"gradient_length": 4} if hasattr(cfg, "gradient_length") else {}),
                   env=replace(cfg.env, num_envs=8, num_threads=1))


TEACHERS = (
    Stage("a", "fresh", _tiny(teacher_config(2, lateral_lift=0.25))),
    Stage("b", "lift 0.5, std x 0.5 held", _tiny(teacher_config(3, std_scale=0.5,
                                                                hold_std=True)), source="a"),
    Stage("final", "on", _tiny(replace(TeacherConfig(), iterations=4)), source="b",
          ships_as="llc_teacher.pt", ships_training_state=True),
    Stage("told", "told", TellConfig(), source="final", ships_as="llc_teacher_told.pt"),
)
STUDENTS = (
    Stage("s1", "fresh", _tiny(student_config(2)), teacher="a"),
    Stage("s2", "told, stairs labels, a quarter teacher-driven",
          _tiny(student_config(3, learning_rate=2e-4, rollout_std=0.2,
                               teacher_driven_share=0.25)),
          source="s1", teacher="told", stairs_teacher="final", ships_as="llc_student.pt",
          ships_training_state=True),
)


@pytest.mark.slow
def test_the_pipelines_run_their_stages_in_order_resume_and_ship(tmp_path):
    runs, out = tmp_path / "runs", tmp_path / "checkpoints"
    # a stage cut by the wall-clock limit after its first chunk stops the pipeline ...
    summary = run_pipeline("teacher", runs=runs, out_dir=out, max_wall_s=1e-6, stages=TEACHERS)
    assert [(s["stage"], s["iterations"], s["complete"]) for s in summary] == [("a", 1, False)]
    # ... and the next run resumes it where it stopped, then runs the rest
    summary = run_pipeline("teacher", runs=runs, out_dir=out, stages=TEACHERS)
    assert [(s["stage"], s["complete"]) for s in summary] == [
        ("a", True), ("b", True), ("final", True), ("told", True)]
    a = json.loads((runs / "teacher" / "a" / "llc_teacher.json").read_text())
    assert [r["start_iteration"] for r in a["runs"]] == [0, 1]
    assert a["stage"] == "a" and a["env_steps"] == 2 * 4 * 8 and a["earlier_stages"] == []
    assert a["recipe"] == "policies/llc/training/recipe.py"
    assert layout.policy_lateral_lift(a["layout"]) == 0.25
    # a new stage goes on from its source's training state with its own gait prior and its
    # action std scaled, held where it set it
    std = {name: torch.load(training_state_path(runs / "teacher" / name / "llc_teacher.pt"),
                            weights_only=False)["actor_state_dict"]["distribution.std_param"]
           for name in ("a", "b")}
    assert torch.allclose(std["b"], 0.5 * std["a"])
    b = json.loads((runs / "teacher" / "b" / "llc_teacher.json").read_text())
    assert layout.policy_lateral_lift(b["layout"]) == 0.5
    assert b["started_at"] == {"iterations": 2, "env_steps": 64} and b["env_steps"] == 96
    assert [s["stage"] for s in b["earlier_stages"]] == ["a"]
    # the shipped stages land under their names, with the training state where kept
    final = json.loads((out / "llc_teacher.json").read_text())
    assert final["stage"] == "final" and final["iterations"] == 4
    assert [s["stage"] for s in final["earlier_stages"]] == ["a", "b"]
    assert training_state_path(out / "llc_teacher.pt").is_file()
    told = json.loads((out / "llc_teacher_told.json").read_text())
    assert told["stage"] == "told" and told["told_joint_friction"]["c2_nm"] == 0.45
    assert [s["stage"] for s in told["earlier_stages"]] == ["a", "b", "final"]
    assert not training_state_path(out / "llc_teacher_told.pt").exists()
    # run again, every stage is done
    again = run_pipeline("teacher", runs=runs, out_dir=out, stages=TEACHERS)
    assert all(s.get("skipped") for s in again)

    summary = run_pipeline("student", runs=runs, out_dir=out, stages=STUDENTS,
                           teacher_stages=TEACHERS)
    assert [(s["stage"], s["complete"]) for s in summary] == [("s1", True), ("s2", True)]
    # a fresh student starts from its teacher's curricula and acts through its gait prior
    s1 = json.loads((runs / "student" / "s1" / "llc_student.json").read_text())
    assert layout.policy_lateral_lift(s1["layout"]) == 0.25
    assert s1["teacher"] == str(runs / "teacher" / "a" / "llc_teacher.pt")
    student = json.loads((out / "llc_student.json").read_text())
    assert student["teacher"] == str(out / "llc_teacher_told.pt")
    assert student["stairs_teacher"] == str(out / "llc_teacher.pt")
    assert layout.policy_lateral_lift(student["layout"]) == 0.5
    assert student["config"]["teacher_driven_share"] == 0.25
    assert [s["stage"] for s in student["earlier_stages"]] == ["s1"]
    assert student["env_steps"] == 3 * 4 * 8
    # the new stage distils from its own teacher (not the one in its source's training
    # state), at its own learning rate and rollout noise
    state = torch.load(training_state_path(out / "llc_student.pt"), weights_only=False)
    told_weights = load_checkpoint(out / "llc_teacher_told.pt",
                                   layout.expected_signature)["state_dict"]
    for name, value in told_weights.items():
        assert torch.equal(state["teacher_state_dict"][name], value), name
    assert [g["lr"] for g in state["optimizer_state_dict"]["param_groups"]] == [2e-4]
    assert torch.equal(state["student_state_dict"]["distribution.std_param"],
                       torch.full((16,), 0.2))
    policy = LLCPolicy(out / "llc_student.pt")
    assert policy.is_recurrent and policy.group == "student"
    actions = policy.act(np.zeros((1, layout.STUDENT_OBS_DIM)))
    assert actions.shape == (1, 16) and np.isfinite(actions).all()


def test_a_stage_without_its_sources_output_is_refused_before_anything_is_written(tmp_path):
    with pytest.raises(StageError, match="stage 'b' needs the output of the teacher stage 'a' "
                                         r"\(its source\)"):
        run_pipeline("teacher", "b", runs=tmp_path / "runs", out_dir=tmp_path / "ck",
                     stages=TEACHERS)
    with pytest.raises(StageError, match="stage 's1' needs the output of the teacher stage "
                                         r"'a' \(its teacher\)"):
        run_pipeline("student", "s1", runs=tmp_path / "runs", out_dir=tmp_path / "ck",
                     stages=STUDENTS, teacher_stages=TEACHERS)
    assert not (tmp_path / "runs").exists() and not (tmp_path / "ck").exists()


def test_a_fresh_run_sets_the_earlier_one_aside(tmp_path):
    run = tmp_path / "llc_teacher"
    assert set_aside_earlier_run(run) is None  # nothing there: nothing to do
    run.mkdir()
    (run / "curriculum.json").write_text("{}")
    assert set_aside_earlier_run(run) is None  # no checkpoints: the folder is reused
    (run / "model_120.pt").write_bytes(b"weights")
    aside = set_aside_earlier_run(run)
    assert not run.exists() and aside.parent == tmp_path
    assert aside.name.startswith("llc_teacher-")
    assert (aside / "model_120.pt").read_bytes() == b"weights"
    assert (aside / "curriculum.json").read_text() == "{}"


def test_a_fresh_teacher_acts_on_the_prior():
    # PyTorch's default init gives unit-variance observations actions of 0.08 on average and
    # up to 0.45 (0.22 rad at a leg, 2.2 rad/s at a wheel); the shrunk output layer keeps them
    # within 0.01 of zero, i.e. on the feed-forward.
    torch.manual_seed(0)
    obs = TensorDict({"teacher": torch.randn(256, layout.TEACHER_OBS_DIM)}, batch_size=[256])
    actor = MLPModel(obs, {"actor": ["teacher"]}, "actor", layout.NUM_ACTIONS,
                     **model_kwargs(teacher_architecture(TeacherConfig())))
    assert actor(obs).detach().abs().max() > 0.1
    start_at_prior(actor)
    assert actor(obs).detach().abs().max() < 0.01


def test_a_checkpoint_carries_its_gait_prior(tmp_path):
    # the shipped pair trots sideways with the 0.5 rad lift it was trained on
    committed = load_checkpoint(CHECKPOINT_DIR / "llc_teacher.pt", layout.expected_signature)
    assert layout.policy_lateral_lift(committed["layout"]) == 0.5
    assert LLCPolicy.load("llc-teacher").lateral_lift == 0.5
    assert LLCPolicy.load("llc").lateral_lift == 0.5
    # one trained with another lateral lift runs with its own ...
    lifted = tmp_path / "llc_teacher.pt"
    save_checkpoint(lifted, committed["state_dict"], committed["architecture"],
                    layout.layout_signature(0.25), {"kind": "llc_teacher"})
    assert LLCPolicy(lifted).lateral_lift == 0.25
    # ... but every other part of the prior is the code's
    other = layout.layout_signature(0.5)
    other["leg_feedforward"]["trot_gait"]["lift"] = 0.3
    save_checkpoint(lifted, committed["state_dict"], committed["architecture"], other,
                    {"kind": "llc_teacher"})
    with pytest.raises(CheckpointError, match=r"trot_gait\.lift: file has 0\.3, code has 0\.25"):
        LLCPolicy(lifted)
