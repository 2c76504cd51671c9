from cli.common import emit


def test_results_print_as_aligned_lines_and_tables_as_rows(capsys):
    emit({"fall_rate": 0.25, "flat_grid": [{"command": [0.0, 0.0, 1.0], "fell": False},
                                            {"command": [1.0, 0.0, 0.0], "fell": True}]}, False)
    assert capsys.readouterr().out.splitlines() == [
        "fall_rate  0.25", "flat_grid", "  command [0.0, 0.0, 1.0]  fell False",
        "  command [1.0, 0.0, 0.0]  fell True"]
