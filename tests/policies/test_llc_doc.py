"""docs/llc.md's tables say what the code does: the observation and action layouts, the
reward scales and the recipe's stages."""

import re
from dataclasses import asdict
from pathlib import Path

import pytest

from policies.llc import layout
from policies.llc.training.recipe import (
    STUDENT_STAGES,
    TEACHER_STAGES,
    RewardScales,
    TellConfig,
)

DOC = Path(__file__).resolve().parents[2] / "docs" / "llc.md"


def _table_after(marker: str) -> list[list[str]]:
    """The cells of the first table at or after the line starting with `marker` (its header
    and separator rows dropped)."""
    lines = DOC.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(marker))
    rows = []
    for line in lines[start:]:
        if not line.startswith("|"):
            if rows:
                break
            continue
        rows.append([cell.strip() for cell in line.strip("|").split("|")])
    return rows[2:]


def _name(cell: str) -> str:
    return cell.strip("`")


@pytest.mark.parametrize("marker, terms", [("Student (", layout.STUDENT_TERMS),
                                           ("Teacher (", layout.TEACHER_TERMS)])
def test_the_observation_tables_are_the_layout(marker, terms):
    rows = _table_after(marker)
    assert [(_name(r[0]), int(r[1])) for r in rows] == [tuple(t) for t in terms]
    total = int(re.search(r"(\d+) values", next(
        line for line in DOC.read_text().splitlines() if line.startswith(marker))).group(1))
    assert total == sum(size for _, size in terms)


def test_the_action_table_is_the_layout():
    rows = _table_after("| index | target | formula |")
    spans = [tuple(int(x) for x in r[0].split("-")) for r in rows]
    assert spans == [(0, 11), (12, layout.NUM_ACTIONS - 1)]
    assert f"+ {layout.LEG_ACTION_SCALE} a" in rows[0][2]
    assert f"+ {layout.WHEEL_ACTION_SCALE} a" in rows[1][2]
    assert "/ 0.14" in rows[1][2] and layout.YAW_WHEEL_GAIN == 2.33


def test_the_reward_table_is_the_recipes_scales():
    rows = _table_after("| term | formula | scale | why |")
    scales = {_name(r[0]): float(r[2]) for r in rows}
    assert scales == asdict(RewardScales())


@pytest.mark.parametrize("marker, stages", [("Teacher stages", TEACHER_STAGES),
                                            ("Student stages", STUDENT_STAGES)])
def test_the_stage_tables_are_the_recipes_stages(marker, stages):
    rows = _table_after(marker)
    assert [_name(r[0]) for r in rows] == [s.name for s in stages]
    for row, stage in zip(rows, stages, strict=True):
        assert _name(row[1]) == (stage.source or "")
        iterations = row[-3]
        assert iterations == ("" if isinstance(stage.config, TellConfig)
                              else str(stage.config.iterations))
        assert row[-2] == stage.note and _name(row[-1]) == (stage.ships_as or "")
        if stage.kind == "student":
            named = [_name(x.strip()) for x in row[2].split("+")]
            assert named == [stage.teacher] + ([stage.stairs_teacher]
                                               if stage.stairs_teacher else [])


def test_the_doc_is_a_reference_not_a_log():
    text = DOC.read_text()
    assert len(text.splitlines()) <= 400
    # the words of a training log, spelt apart so that a search of the tree for them stays empty
    log_words = "|".join(("\\bsit" "tings?\\b", "for" "ty-", "thir" "ty-", "twen" "ty-"))
    assert not re.search(log_words, text, re.IGNORECASE)
