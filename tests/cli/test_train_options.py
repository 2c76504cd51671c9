"""`citynav train llc-teacher | llc-student`: the recipe's stages listed, bad options and
unknown or unready stages refused with a one-line reason before anything is built."""

import json

from typer.testing import CliRunner

from cli.main import app
from policies.llc.training.recipe import STUDENT_STAGES, TEACHER_STAGES


def _invoke(*args):
    return CliRunner().invoke(app, ["train", *args])


def test_the_stages_are_listed_in_order_with_what_they_ship():
    result = _invoke("llc-teacher", "--list", "--json")
    assert result.exit_code == 0, result.stderr
    stages = json.loads(result.stdout)["stages"]
    assert [s["stage"] for s in stages] == [s.name for s in TEACHER_STAGES]
    assert stages[0] == {"stage": "fresh", "source": None, "iterations": 640,
                         "changes": TEACHER_STAGES[0].note}
    shipped = {s["stage"]: s["ships_as"] for s in stages if "ships_as" in s}
    assert shipped == {"stairs-share": "llc_teacher.pt", "told": "llc_teacher_told.pt",
                       "stairs": "stairs_teacher.pt"}
    result = _invoke("llc-student", "--list", "--json")
    last = json.loads(result.stdout)["stages"][-1]
    assert len(json.loads(result.stdout)["stages"]) == len(STUDENT_STAGES)
    assert last == {"stage": "stairs-labels", "source": "teacher-driven", "iterations": 10401,
                    "changes": STUDENT_STAGES[-1].note, "teacher": "told",
                    "stairs_teacher": "stairs", "ships_as": "llc_student.pt"}


def test_the_help_lists_the_short_option_list():
    result = _invoke("llc-student", "--help")
    assert result.exit_code == 0
    for option in ("--stage", "--runs", "--out-dir", "--max-hours", "--fresh", "--list",
                   "--json"):
        assert option in result.stdout
    assert "--teacher" not in result.stdout and "--learning-rate" not in result.stdout


def test_an_unknown_or_unready_stage_is_refused_by_name(tmp_path):
    args = ["--runs", str(tmp_path / "runs"), "--out-dir", str(tmp_path / "ck")]
    result = _invoke("llc-teacher", "--stage", "warp-drive", *args)
    assert result.exit_code != 0 and result.stdout == ""
    assert result.stderr.startswith("error: no stage 'warp-drive'; the stages are fresh, ")
    # a stage whose source has not run (and does not ship) names what to run first
    result = _invoke("llc-student", "--stage", "stairs-labels", *args)
    assert result.exit_code != 0
    assert ("error: stage 'stairs-labels' needs the output of the student stage "
            "'teacher-driven' (its source): run `citynav train llc-student --stage "
            "teacher-driven` first") in result.stderr
    result = _invoke("llc-teacher", "--max-hours", "0", *args)
    assert result.exit_code != 0 and "--max-hours 0.0: expected a positive time" in result.stderr
    assert not (tmp_path / "runs").exists() and not (tmp_path / "ck").exists()
