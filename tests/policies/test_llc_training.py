"""Checkpoints (round trip, refusal of a mismatched layout) and two-iteration training runs."""

import json
from dataclasses import replace

import numpy as np
import pytest
import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint, save_checkpoint
from policies.llc import layout
from policies.llc.policy import LLCPolicy
from policies.llc.train import (
    StudentTrainConfig,
    TeacherTrainConfig,
    iterations_within_budget,
    model_kwargs,
    set_aside_earlier_run,
    start_at_prior,
    teacher_architecture,
    train_student,
    train_teacher,
    training_state_path,
    with_overrides,
    with_policy_layout_of,
    with_reward_scales,
    with_settings_kept_from,
)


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


@pytest.mark.slow
def test_two_iteration_teacher_then_student_training(tmp_path):
    teacher_cfg = with_overrides(replace(TeacherTrainConfig(), iterations=2, save_interval=1,
                                         num_steps_per_env=4), num_envs=8, num_threads=1,
                                 lateral_probability=0.6)
    teacher_cfg = with_reward_scales(teacher_cfg, {"unprompted_stepping": 2.0})
    teacher_out = tmp_path / "llc_teacher.pt"
    summary = train_teacher(teacher_cfg, tmp_path / "teacher_run", teacher_out)
    assert summary["iterations"] == 2
    meta = json.loads(teacher_out.with_suffix(".json").read_text())
    assert meta["kind"] == "llc_teacher" and meta["env_steps"] == 2 * 4 * 8
    assert meta["layout"] == json.loads(json.dumps(layout.layout_signature()))

    # resume: a second sitting continues instead of starting over, from the run folder or,
    # on a fresh clone without it, from the training state kept beside the checkpoint
    assert training_state_path(teacher_out).is_file()
    assert training_state_path(teacher_out).with_suffix(".json").is_file()
    # the curricula go on too: a command scale the first sitting cannot reach (it starts at
    # 0.5 and moves by 0.01 at most per env step, 2 x 4 of them) comes back from the run
    # folder's curriculum.json
    state = torch.load(training_state_path(teacher_out), weights_only=False)["infos"]
    saved = json.loads((tmp_path / "teacher_run" / "curriculum.json").read_text())
    assert saved == state["curriculum"] and 0.5 <= saved["command_scale"] <= 0.58
    saved["command_scale"] = 0.8
    (tmp_path / "teacher_run" / "curriculum.json").write_text(json.dumps(saved))
    # ... with the first sitting's reward scales and share where this one gives none
    more = with_reward_scales(with_overrides(replace(teacher_cfg, iterations=3),
                                             lateral_probability=0.3),
                              {"unprompted_stepping": 0.0})
    assert train_teacher(more, tmp_path / "teacher_run", teacher_out,
                         given=frozenset())["iterations"] == 3
    kept = json.loads(teacher_out.with_suffix(".json").read_text())["config"]["env"]
    assert kept["lateral_probability"] == 0.6 and kept["rewards"]["unprompted_stepping"] == 2.0
    resumed = json.loads((tmp_path / "teacher_run" / "curriculum.json").read_text())
    assert resumed["command_scale"] == pytest.approx(0.8, abs=0.04)  # 4 env steps on
    more = replace(teacher_cfg, iterations=4)
    assert train_teacher(more, tmp_path / "fresh_clone_run", teacher_out)["iterations"] == 4
    sittings = json.loads(teacher_out.with_suffix(".json").read_text())["sittings"]
    assert [x["start_iteration"] for x in sittings] == [0, 2, 3]

    student_cfg = with_overrides(replace(StudentTrainConfig(), iterations=2, save_interval=1,
                                         num_steps_per_env=4, gradient_length=4,
                                         teacher_checkpoint=str(teacher_out)),
                                 num_envs=8, num_threads=1)
    student_out = tmp_path / "llc_student.pt"
    # a fresh student starts from the teacher's curricula, kept in the teacher's metadata
    meta = json.loads(teacher_out.with_suffix(".json").read_text())
    meta["curriculum"]["command_scale"] = 0.9
    teacher_out.with_suffix(".json").write_text(json.dumps(meta))
    train_student(student_cfg, tmp_path / "student_run", student_out)
    distilled_on = json.loads((tmp_path / "student_run" / "curriculum.json").read_text())
    assert distilled_on["command_scale"] == pytest.approx(0.9, abs=0.08)  # 2 x 4 env steps on
    policy = LLCPolicy(student_out)
    assert policy.is_recurrent and policy.group == "student"
    actions = policy.act(np.zeros((1, layout.STUDENT_OBS_DIM)))
    assert actions.shape == (1, 16) and np.isfinite(actions).all()

    # resuming with another teacher distils from that one, not from the teacher stored in the
    # student's training state (rsl-rl's load restores it)
    first = load_checkpoint(teacher_out, layout.expected_signature)
    moved = {k: v + 0.25 if v.is_floating_point() else v for k, v in first["state_dict"].items()}
    other_teacher = tmp_path / "other_teacher.pt"
    save_checkpoint(other_teacher, moved, first["architecture"], layout.layout_signature(),
                    {"kind": "llc_teacher", "iterations": 99})
    # ... at the configured learning rate, not the 1e-3 saved with the optimizer state, and
    # with the configured rollout noise, not the 0.05 saved with the student's weights
    train_student(replace(student_cfg, iterations=3, teacher_checkpoint=str(other_teacher),
                          learning_rate=2e-4, rollout_std=0.2), tmp_path / "student_run",
                  student_out)
    state = torch.load(training_state_path(student_out), weights_only=False)
    for name, value in moved.items():
        assert torch.equal(state["teacher_state_dict"][name], value), name
    assert [g["lr"] for g in state["optimizer_state_dict"]["param_groups"]] == [2e-4]
    assert torch.equal(state["student_state_dict"]["distribution.std_param"],
                       torch.full((16,), 0.2))
    # a stage whose wall-clock budget is spent trains no further
    spent = replace(student_cfg, iterations=5, stage_budget_s=0.0)
    assert train_student(spent, tmp_path / "student_run", student_out)["iterations"] == 3
    sittings = json.loads(student_out.with_suffix(".json").read_text())["sittings"]
    assert [(x["start_iteration"], x["teacher_iterations"]) for x in sittings] == [(0, 4),
                                                                                 (2, 99)]
    # ... but a new stage from it has a budget of its own and records the stage before
    stage2 = tmp_path / "stage2" / "llc_student.pt"
    assert train_student(replace(student_cfg, iterations=4), tmp_path / "stage2_run", stage2,
                         new_stage_from=student_out)["iterations"] == 4
    meta = json.loads(stage2.with_suffix(".json").read_text())
    assert [x["start_iteration"] for x in meta["sittings"]] == [3]
    assert [x["iterations"] for x in meta["earlier_stages"]] == [3]
    assert meta["earlier_stages"][0]["sittings"] == sittings
    # a student whose training state was not kept starts a stage from its weights alone: at
    # a learning rate of zero they come out as they went in (the observation normalizer's
    # running statistics go on from theirs), counted on from its iterations
    bare = tmp_path / "bare" / "llc_student.pt"
    bare.parent.mkdir()
    for suffix in (".pt", ".json"):
        bare.with_suffix(suffix).write_bytes(stage2.with_suffix(suffix).read_bytes())
    stage3 = tmp_path / "stage3" / "llc_student.pt"
    assert train_student(replace(student_cfg, iterations=6, learning_rate=0.0),
                         tmp_path / "stage3_run", stage3, new_stage_from=bare)["iterations"] == 6
    went_in = load_checkpoint(bare, layout.expected_signature)["state_dict"]
    came_out = load_checkpoint(stage3, layout.expected_signature)["state_dict"]
    assert went_in.keys() == came_out.keys()
    for name, value in went_in.items():
        if "normalizer" not in name:
            assert torch.equal(came_out[name], value), name
    samples = 2 * 4 * 8  # iterations x steps x envs
    assert came_out["obs_normalizer.count"] == went_in["obs_normalizer.count"] + samples
    meta = json.loads(stage3.with_suffix(".json").read_text())
    assert [x["start_iteration"] for x in meta["sittings"]] == [4]
    assert [x["iterations"] for x in meta["earlier_stages"]] == [3, 4]
    # a sitting that resumes a run folder with another --out goes on with the folder's record
    # of its sittings and stages (the forty-first sitting's lost them: they were read from
    # the new --out, which had none)
    moved = tmp_path / "moved" / "llc_student.pt"
    assert train_student(replace(student_cfg, iterations=7, learning_rate=0.0),
                         tmp_path / "stage3_run", moved)["iterations"] == 7
    meta = json.loads(moved.with_suffix(".json").read_text())
    assert [x["start_iteration"] for x in meta["sittings"]] == [4, 6]
    assert [x["iterations"] for x in meta["earlier_stages"]] == [3, 4]
    with pytest.raises(CheckpointError, match="starts from a student checkpoint .this one is "
                                              "'llc_teacher'. or from its other_teacher_train"):
        train_student(student_cfg, tmp_path / "r", tmp_path / "r" / "llc_student.pt",
                      new_stage_from=other_teacher)

    # a stage with the belief decoder, from a training state without one: the decoder starts
    # fresh and lives in the training state only; the exported student keeps its layout
    belief = replace(student_cfg, iterations=5, reconstruction_weight=1.0)
    stage4 = tmp_path / "stage4" / "llc_student.pt"
    assert train_student(belief, tmp_path / "stage4_run", stage4,
                         new_stage_from=stage2)["iterations"] == 5
    state = torch.load(training_state_path(stage4), weights_only=False)
    assert state["decoder_state_dict"]["weight"].shape == (10, student_cfg.rnn_hidden_dim)
    exported = load_checkpoint(stage4, layout.expected_signature)["state_dict"]
    assert exported.keys() == went_in.keys()
    assert LLCPolicy(stage4).act(np.zeros((1, layout.STUDENT_OBS_DIM))).shape == (1, 16)
    # ... and a sitting that goes on from it resumes the decoder it trained
    first_decoder = state["decoder_state_dict"]["weight"].clone()
    assert train_student(replace(belief, iterations=6), tmp_path / "stage4_run",
                         stage4)["iterations"] == 6
    state = torch.load(training_state_path(stage4), weights_only=False)
    moved = (state["decoder_state_dict"]["weight"] - first_decoder).abs().max()
    assert 0 < moved < 0.01  # a step of the decoder's Adam (3e-3) from it, not a fresh draw
    # a stage on from it that reconstructs the joint friction alone starts a decoder of two rows
    friction = replace(belief, iterations=7, reconstruction_terms=("actuator_friction",))
    stage5 = tmp_path / "stage5" / "llc_student.pt"
    assert train_student(friction, tmp_path / "stage5_run", stage5,
                         new_stage_from=stage4)["iterations"] == 7
    state = torch.load(training_state_path(stage5), weights_only=False)
    assert state["decoder_state_dict"]["weight"].shape == (2, student_cfg.rnn_hidden_dim)
    # a stage that weighs the samples before falls and lets the teacher drive a quarter of the
    # robots, without the decoder: no decoder saved, the settings in the metadata, and the
    # student's layout kept
    weighted = replace(student_cfg, iterations=8, fall_weight=5.0, teacher_driven_share=0.25,
                       posture_anchor=0.5)
    stage6 = tmp_path / "stage6" / "llc_student.pt"
    assert train_student(weighted, tmp_path / "stage6_run", stage6,
                         new_stage_from=stage5)["iterations"] == 8
    assert "decoder_state_dict" not in torch.load(training_state_path(stage6),
                                                  weights_only=False)
    stage6_config = json.loads(stage6.with_suffix(".json").read_text())["config"]
    assert (stage6_config["fall_weight"], stage6_config["teacher_driven_share"],
            stage6_config["posture_anchor"]) == (5.0, 0.25, 0.5)
    assert load_checkpoint(stage6, layout.expected_signature)["state_dict"].keys() == \
        went_in.keys()


def test_a_chunk_is_cut_to_what_is_left_of_the_stage_budget():
    # 6721 s of 7200 spent at 8.5 s per iteration: 479 s left, room for 56 iterations
    assert iterations_within_budget(20, 6721.0, 8.5, 7200.0) == 20
    assert iterations_within_budget(20, 7100.0, 8.5, 7200.0) == 11  # 100 s: 11.8 iterations
    assert iterations_within_budget(20, 7195.0, 8.5, 7200.0) == 0
    assert iterations_within_budget(20, 7300.0, 8.5, 7200.0) == 0
    # no pace measured yet: the whole chunk, unless the budget is already spent
    assert iterations_within_budget(20, 0.0, None, 7200.0) == 20
    assert iterations_within_budget(20, 7200.0, None, 7200.0) == 0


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
                     **model_kwargs(teacher_architecture(TeacherTrainConfig())))
    assert actor(obs).detach().abs().max() > 0.1
    start_at_prior(actor)
    assert actor(obs).detach().abs().max() < 0.01


def test_reward_scales_are_set_by_name_and_unknown_names_refused():
    cfg = with_reward_scales(TeacherTrainConfig(), {"wheel_power_circulation": 3e-3})
    assert cfg.env.rewards.wheel_power_circulation == 3e-3
    assert cfg.env.rewards.torque == TeacherTrainConfig().env.rewards.torque == 1e-5
    assert with_reward_scales(cfg, {}) == cfg
    with pytest.raises(ValueError, match="unknown reward term.*wheel_power; the terms are "
                       "action_smoothness, "):
        with_reward_scales(cfg, {"wheel_power": 1.0})


def test_a_run_that_goes_on_keeps_the_reward_scales_and_share_not_given():
    # the committed teacher's last stage trained with unprompted_stepping=1.0 and
    # wheel_split=0.2 (both off by default) on the default share 0.3
    trained = json.loads((CHECKPOINT_DIR / "llc_teacher.json").read_text())["config"]
    trained["env"]["lateral_probability"] = 0.5
    default = TeacherTrainConfig()
    kept = with_settings_kept_from(default, trained, frozenset())
    assert kept.env.rewards.unprompted_stepping == 1.0 and kept.env.rewards.wheel_split == 0.2
    assert kept.env.lateral_probability == 0.5
    assert kept.env.rewards.torque == 1e-5 and kept.iterations == default.iterations
    # what this command line gave wins over the checkpoint
    given = with_reward_scales(default, {"unprompted_stepping": 2.0})
    given = with_settings_kept_from(given, trained, frozenset({"unprompted_stepping"}))
    assert given.env.rewards.unprompted_stepping == 2.0 and given.env.rewards.wheel_split == 0.2
    chosen = replace(default, env=replace(default.env, lateral_probability=0.4))
    chosen = with_settings_kept_from(chosen, trained, frozenset({"lateral_probability"}))
    assert chosen.env.lateral_probability == 0.4
    # an API caller that passes no `given` chose everything; an old config without the
    # share (or a term since removed) keeps what it has
    assert with_settings_kept_from(default, trained, None) is default
    del trained["env"]["lateral_probability"]
    trained["env"]["rewards"]["removed_term"] = 3.0
    assert with_settings_kept_from(default, trained, frozenset()).env.lateral_probability == 0.3


def test_a_checkpoint_carries_its_gait_prior(tmp_path):
    # the committed pair trots sideways with the 0.5 rad lift it was trained on, and a
    # student distilled from its teacher acts through the same prior
    committed = load_checkpoint(CHECKPOINT_DIR / "llc_teacher.pt", layout.expected_signature)
    assert layout.lateral_lift_of(committed["layout"]) == 0.5
    assert LLCPolicy.load("llc-teacher").lateral_lift == 0.5
    assert LLCPolicy.load("llc").lateral_lift == 0.5
    student = with_policy_layout_of(StudentTrainConfig(), committed["layout"])
    assert student.env.gait_lateral_lift == 0.5
    assert TeacherTrainConfig().env.gait_lateral_lift == layout.GAIT_LIFT == 0.25

    # one from before the lift was a parameter (none recorded) trotted with GAIT_LIFT
    older = tmp_path / "older" / "llc_teacher.pt"
    older.parent.mkdir()
    save_checkpoint(older, committed["state_dict"], committed["architecture"],
                    layout.layout_signature(None), {"kind": "llc_teacher"})
    assert LLCPolicy(older).lateral_lift == 0.25

    # one trained with another lateral lift runs with its own ...
    lifted = tmp_path / "llc_teacher.pt"
    save_checkpoint(lifted, committed["state_dict"], committed["architecture"],
                    layout.layout_signature(0.5), {"kind": "llc_teacher"})
    assert LLCPolicy(lifted).lateral_lift == 0.5
    # ... but every other part of the prior is the code's
    other = layout.layout_signature(0.5)
    other["leg_feedforward"]["trot_gait"]["lift"] = 0.3
    save_checkpoint(lifted, committed["state_dict"], committed["architecture"], other,
                    {"kind": "llc_teacher"})
    with pytest.raises(CheckpointError, match=r"trot_gait\.lift: file has 0\.3, code has 0\.25"):
        LLCPolicy(lifted)
