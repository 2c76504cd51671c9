"""Options of `citynav train`: parsed into the training config, bad ones refused by name
before any environment is built."""

import pytest
from typer.testing import CliRunner

from cli.main import app
from cli.train_commands import given_settings, parse_scales, parse_widths


def test_reward_scales_and_widths_parse():
    assert parse_scales(["wheel_power_circulation=3e-3", " torque = 2e-5"]) == {
        "wheel_power_circulation": 3e-3, "torque": 2e-5}
    assert parse_widths("256,128,64") == (256, 128, 64)
    for bad in ("torque", "torque=", "torque=fast"):
        with pytest.raises(ValueError, match=f"--reward '{bad}': expected NAME=SCALE"):
            parse_scales([bad])
    for bad in ("", "256,,64", "256,0", "wide"):
        with pytest.raises(ValueError, match="expected layer widths"):
            parse_widths(bad)


@pytest.mark.parametrize("args, reason", [
    (["--reward", "wheel_fight=1"], "unknown reward term(s) wheel_fight; the terms are"),
    (["--hidden-dims", "256,x"], "--hidden-dims '256,x': expected layer widths"),
    (["--lateral-lift", "1.2"], "--lateral-lift 1.2: expected 0 to 0.8 rad of HFE"),
    (["--lateral-share", "1.5"], "--lateral-share 1.5: expected a share from 0 to 1"),
    (["--flat-share", "-0.2"], "--flat-share -0.2: expected a share from 0 to 1"),
    (["--stairs-share", "1.2"], "--stairs-share 1.2: expected a share from 0 to 1"),
    (["--flat-share", "0.7", "--stairs-share", "0.4"], "expected at most 1 together"),
    (["--steps-share", "-0.1"], "--steps-share -0.1: expected a share from 0 to 1"),
    (["--flat-share", "0.25", "--stairs-share", "0.15", "--steps-share", "0.7"],
     "--flat-share 0.25, --stairs-share 0.15 and --steps-share 0.7: expected at most 1"),
    (["--desired-kl", "0"], "--desired-kl 0.0: expected a positive KL target"),
    (["--std-scale", "0.5"], "--std-scale: only a new stage (--new-stage-from)"),
    (["--new-stage-from", "t0.pt", "--std-scale", "0"], "--std-scale 0.0: expected a factor"),
    (["--new-stage-from", "t0.pt", "--std-scale", "3.5"],
     "--std-scale 3.5: expected a factor above 0, at most 3"),
])
def test_bad_training_options_fail_with_one_line_reason(tmp_path, args, reason):
    result = CliRunner().invoke(app, ["train", "llc-teacher", "--run-dir", str(tmp_path / "run"),
                                      "--out", str(tmp_path / "t.pt"), *args])
    assert result.exit_code != 0 and result.stdout == ""
    assert result.stderr.strip().startswith("error:") and reason in result.stderr
    assert not (tmp_path / "run").exists() and not (tmp_path / "t.pt").exists()


@pytest.mark.parametrize("args, reason", [
    (["--rollout-std", "0"], "--rollout-std 0.0: expected a std above 0"),
    (["--rollout-std", "1.5"], "--rollout-std 1.5: expected a std above 0"),
    (["--reconstruction-weight", "-1"], "--reconstruction-weight -1.0: expected 0 to 10"),
    (["--reconstruct", "actuator_friction,heights"],
     "--reconstruct actuator_friction,heights: cannot reconstruct heights"),
    (["--reconstruct", ","], "--reconstruct ,: cannot reconstruct no terms"),
    (["--fall-weight", "-2"], "--fall-weight -2.0: expected 0 to 100"),
    (["--fall-horizon", "0"], "--fall-horizon 0.0: expected 0.02 to 10 s"),
    (["--posture-anchor", "1.5"], "--posture-anchor 1.5: expected 0 to 1"),
    (["--posture-anchor", "0.5"], "--posture-anchor needs --teacher-driven-share above 0"),
    (["--stairs-teacher", "missing.pt"], "missing.pt: checkpoint not found"),
    (["--steps-teacher", "missing.pt"], "missing.pt: checkpoint not found"),
    (["--steps-share", "1.5"], "--steps-share 1.5: expected a share from 0 to 1"),
    (["--flat-teacher", "missing.pt"], "missing.pt: checkpoint not found"),
])
def test_bad_student_options_are_refused(tmp_path, args, reason):
    result = CliRunner().invoke(app, ["train", "llc-student", "--run-dir", str(tmp_path / "run"),
                                      "--out", str(tmp_path / "s.pt"), *args])
    assert result.exit_code != 0 and result.stdout == ""
    assert f"error: {reason}" in result.stderr
    assert not (tmp_path / "run").exists() and not (tmp_path / "s.pt").exists()


@pytest.mark.parametrize("args, reason", [
    (["--std-scale", "0"], "--std-scale 0.0: expected a factor above 0, at most 2"),
    (["--std-scale", "3"], "--std-scale 3.0: expected a factor above 0, at most 2"),
    (["--learning-rate", "0"], "--learning-rate 0.0: expected above 0, at most 0.01"),
    (["--stairs-share", "1.2"], "--stairs-share 1.2: expected a share from 0 to 1"),
    (["--out", "{student}"], "the stage starts from it; write the result elsewhere"),
    (["--critic-teacher", "{tmp}/none.pt"], "none_training_state.pt, which is not beside it"),
])
def test_bad_finetune_options_are_refused(tmp_path, args, reason):
    student = tmp_path / "s.pt"
    args = [a.format(student=student, tmp=tmp_path) for a in args]
    result = CliRunner().invoke(app, ["train", "llc-finetune", str(student), "--run-dir",
                                      str(tmp_path / "run"), "--out", str(tmp_path / "o.pt"),
                                      *args])
    assert result.exit_code != 0 and result.stdout == ""
    assert result.stderr.strip().startswith("error:") and reason in result.stderr
    assert not (tmp_path / "run").exists() and not (tmp_path / "o.pt").exists()


def test_finetune_refuses_a_missing_student(tmp_path):
    result = CliRunner().invoke(app, ["train", "llc-finetune", str(tmp_path / "s.pt"),
                                      "--run-dir", str(tmp_path / "run")])
    assert result.exit_code != 0 and "s.pt" in result.stderr and "not found" in result.stderr
    assert not (tmp_path / "run").exists()


def test_lateral_share_reaches_the_config_of_teacher_and_student():
    from cli.train_commands import with_lateral_share
    from policies.llc.train import StudentTrainConfig, TeacherTrainConfig

    for cfg in (TeacherTrainConfig(), StudentTrainConfig()):
        assert cfg.env.lateral_probability == 0.3
        assert with_lateral_share(cfg, 0.5).env.lateral_probability == 0.5
        assert with_lateral_share(cfg, None) is cfg
    with pytest.raises(ValueError, match="--lateral-share -0.1: expected a share from 0 to 1"):
        with_lateral_share(TeacherTrainConfig(), -0.1)


def test_terrain_shares_reach_the_curriculum_of_teacher_and_student():
    from cli.train_commands import with_terrain_shares
    from policies.llc.train import StudentTrainConfig, TeacherTrainConfig

    for cfg in (TeacherTrainConfig(), StudentTrainConfig()):
        assert cfg.env.curriculum.flat_share == 0.0 and cfg.env.curriculum.stairs_share == 0.0
        shared = with_terrain_shares(cfg, 0.2)
        assert shared.env.curriculum.flat_share == 0.2
        assert shared.env.curriculum.stairs_share == 0.0
        assert shared.env.curriculum.too_hard_weight == cfg.env.curriculum.too_hard_weight
        both = with_terrain_shares(cfg, 0.25, 0.15).env.curriculum
        assert (both.flat_share, both.stairs_share, both.steps_share) == (0.25, 0.15, 0.0)
        three = with_terrain_shares(cfg, None, 0.1, 0.6).env.curriculum
        assert (three.flat_share, three.stairs_share, three.steps_share) == (0.0, 0.1, 0.6)
        assert with_terrain_shares(cfg, None, None, None) is cfg


def test_the_settings_a_command_line_gives_are_the_ones_a_resumed_run_does_not_keep():
    assert given_settings({"torque": 2e-5, "wheel_split": 0.2}, None) == {"torque",
                                                                         "wheel_split"}
    assert given_settings({}, 0.5) == {"lateral_probability"}
    assert given_settings({}, None) == frozenset()
