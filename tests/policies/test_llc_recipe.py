"""The recipe (policies/llc/training/recipe.py) is the shipped pipeline: its defaults are the
shipped checkpoints' configs, its stages their lineage, and their metadata names files in
the repository only."""

import json
import re
from dataclasses import asdict

import pytest

from policies.checkpoints import CHECKPOINT_DIR
from policies.llc.training.recipe import (
    PIPELINES,
    STUDENT_STAGES,
    TEACHER_STAGES,
    StudentConfig,
    TeacherConfig,
    TellConfig,
    stage_named,
)

# the words of a training log, which metadata keys and values do not use (spelt apart here
# so that a search of the tree for them stays empty)
LOG_WORDS = re.compile("|".join(("\\bsit" "tings?\\b", "for" "ty-", "thir" "ty-", "twen" "ty-")),
                       re.IGNORECASE)
SHIPPED = {(p, s.name): s.ships_as for p, stages in PIPELINES.items() for s in stages
           if s.ships_as}


def _meta(name: str) -> dict:
    return json.loads((CHECKPOINT_DIR / name).with_suffix(".json").read_text())


def _plain(cfg) -> dict:
    return json.loads(json.dumps(asdict(cfg)))  # tuples as the metadata holds them, lists


def test_the_defaults_are_the_shipped_checkpoints_configs():
    assert _plain(TeacherConfig()) == _meta("llc_teacher.pt")["config"]
    assert _plain(StudentConfig()) == _meta("llc_student.pt")["config"]
    assert _plain(stage_named(TEACHER_STAGES, "stairs").config) == \
        _meta("stairs_teacher.pt")["config"]
    told = _meta("llc_teacher_told.pt")["told_joint_friction"]
    assert (told["c1_nms_per_rad"], told["c2_nm"]) == (TellConfig().c1, TellConfig().c2)


@pytest.mark.parametrize("pipeline, name", sorted(SHIPPED))
def test_a_shipped_checkpoints_lineage_is_the_recipes_stages(pipeline, name):
    meta = _meta(SHIPPED[(pipeline, name)])
    assert meta["stage"] == name
    stages = {s.name: s for s in PIPELINES[pipeline]}
    chain, stage = [], stages[name]
    while stage.source is not None:
        stage = stages[stage.source]
        chain.insert(0, stage.name)
    assert [s["stage"] for s in meta["earlier_stages"]] == chain
    for record in meta["earlier_stages"]:
        assert record["iterations"] == stages[record["stage"]].config.iterations
    if not isinstance(stages[name].config, TellConfig):
        assert meta["iterations"] == stages[name].config.iterations


def test_the_stages_name_earlier_stages_and_go_forward():
    for stages in PIPELINES.values():
        seen = {}
        for stage in stages:
            if stage.source is not None:
                source = seen[stage.source]  # an earlier stage of the same pipeline
                if not isinstance(stage.config, TellConfig):
                    assert stage.config.iterations > source.config.iterations, stage.name
            seen[stage.name] = stage
    teachers = [s.name for s in TEACHER_STAGES]
    for stage in STUDENT_STAGES:
        assert stage.teacher in teachers
        assert stage.stairs_teacher is None or stage.stairs_teacher in teachers
    # the shipped student is labelled by the shipped told teacher and the stairs teacher
    last = STUDENT_STAGES[-1]
    assert (last.teacher, last.stairs_teacher, last.ships_as) == ("told", "stairs",
                                                                  "llc_student.pt")


def _strings(value):
    if isinstance(value, dict):
        for v in value.values():
            yield from _strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from _strings(v)
    elif isinstance(value, str):
        yield value


def test_the_committed_metadata_names_repository_files_only():
    files = sorted(p.name for p in CHECKPOINT_DIR.glob("*.json"))
    assert files == ["hlc.json", "hlc_training_state.json", "llc_response.json",
                     "llc_student.json", "llc_student_training_state.json", "llc_teacher.json",
                     "llc_teacher_told.json", "llc_teacher_training_state.json",
                     "stairs_teacher.json"]
    for name in files:
        text = (CHECKPOINT_DIR / name).read_text()
        assert "runs/" not in text and not LOG_WORDS.search(text), name
        for value in _strings(json.loads(text)):
            if value.endswith(".pt") and "/" in value:
                assert (CHECKPOINT_DIR.parents[1] / value).is_file(), (name, value)
    student = _meta("llc_student.pt")
    assert student["teacher"] == "policies/checkpoints/llc_teacher_told.pt"
    assert student["stairs_teacher"] == "policies/checkpoints/stairs_teacher.pt"
    for name in ("llc_teacher", "llc_student"):
        state = json.loads((CHECKPOINT_DIR / f"{name}_training_state.json").read_text())
        assert state["policy_checkpoint"] == f"{name}.pt"
        assert state["iterations_done"] == _meta(f"{name}.pt")["iterations"]
