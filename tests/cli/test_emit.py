import json

from cli.common import emit


def test_results_print_as_aligned_lines_and_tables_as_rows(capsys):
    emit({"fall_rate": 0.25, "flat_grid": [{"command": [0.0, 0.0, 1.0], "fell": False},
                                            {"command": [1.0, 0.0, 0.0], "fell": True}]}, False)
    assert capsys.readouterr().out.splitlines() == [
        "fall_rate  0.25", "flat_grid", "  command [0.0, 0.0, 1.0]  fell False",
        "  command [1.0, 0.0, 0.0]  fell True"]


def test_unmeasured_figures_are_null_in_json(capsys):
    # turning in place the robot hardly translates, so its COT is undefined (NaN in Python)
    emit({"cot_mech": float("nan"), "distance_m": 0.219,
          "grid": [{"error": float("inf"), "command": (0.0, 0.0, 1.0)}]}, True)
    out = capsys.readouterr().out
    assert "NaN" not in out and "Infinity" not in out
    assert json.loads(out) == {"cot_mech": None, "distance_m": 0.219,
                               "grid": [{"error": None, "command": [0.0, 0.0, 1.0]}]}
