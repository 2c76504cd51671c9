"""`citynav route`, `graph validate / import / export` and `bench route --quick`."""

import json
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from cli.main import app
from tests.navsite import SIDE_34, square_graph_doc, write_site

runner = CliRunner()


@pytest.fixture
def maps(tmp_path, monkeypatch):
    monkeypatch.setenv("CITYNAV_DATA_DIR", str(tmp_path / "data"))
    write_site(tmp_path / "maps", "test", square_graph_doc())
    return tmp_path / "maps"


def invoke(*args: str):
    return runner.invoke(app, list(args))


def test_route_on_a_graph_file(maps):
    result = invoke("route", "--graph", str(maps / "test" / "graph.geojson"),
                    "--from", "1", "--to", "3", "--json")
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["nodes"] == [1, 2, 3] and out["length_m"] == pytest.approx(20.0)
    snapped = json.loads(invoke("route", "--site", "test", "--maps", str(maps), "--from",
                                "0.3,10.6", "--to", "3", "--json").stdout)
    assert snapped["nodes"] == [4, 3]
    assert snapped["length_m"] == pytest.approx(SIDE_34, abs=1e-3)


def test_unreachable_goal_exits_non_zero_with_a_reason(maps):
    result = invoke("route", "--site", "test", "--maps", str(maps), "--from", "5", "--to", "1")
    assert result.exit_code != 0
    assert "no route from node 5 to node 1" in result.stderr
    assert invoke("route", "--site", "test", "--maps", str(maps), "--from", "1",
                  "--to", "99").exit_code != 0
    both = invoke("route", "--site", "test", "--graph", "x", "--from", "1", "--to", "2")
    assert both.exit_code != 0 and "exactly one" in both.stderr


def test_validate_lists_every_problem_and_fails_only_on_errors(maps, tmp_path):
    good = invoke("graph", "validate", str(maps / "test" / "graph.geojson"), "--json")
    assert good.exit_code == 0
    report = json.loads(good.stdout)
    assert report["valid"] and report["errors"] == 0
    assert {(p["code"], p["feature_id"]) for p in report["problems"]} == {
        ("disconnected-node", 5), ("unreachable-goal", 5)}
    doc = square_graph_doc()
    doc["features"][-1]["properties"]["endid"] = 9
    doc["features"][0]["properties"].pop("id")
    bad_file = tmp_path / "bad.geojson"
    bad_file.write_text(json.dumps(doc))
    bad = invoke("graph", "validate", str(bad_file))
    assert bad.exit_code == 1
    assert "dangling-edge (id 201" in bad.stdout
    assert "missing-id (feature #0)" in bad.stdout


def test_import_replaces_the_graph_and_keeps_the_previous_version(maps, tmp_path):
    graph_path = maps / "test" / "graph.geojson"
    original = graph_path.read_text()
    doc = square_graph_doc()
    doc["features"] = [f for f in doc["features"] if f["properties"]["id"] not in (5, 201)]
    new_file = tmp_path / "new.geojson"
    new_file.write_text(json.dumps(doc))
    result = invoke("graph", "import", str(new_file), "--site", "test", "--maps", str(maps),
                    "--json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["version"] == 2  # 1 is what was on disk before
    assert json.loads(graph_path.read_text()) == doc
    exported = invoke("graph", "export", "--site", "test", "--maps", str(maps))
    assert json.loads(exported.stdout) == doc

    from app.store import Store
    store = Store(f"sqlite:///{tmp_path / 'data' / 'citynav.db'}")
    assert json.loads(store.graph_version_content("test", 1)) == json.loads(original)
    store.close()

    doc["features"][-1]["properties"]["startid"] = 77
    new_file.write_text(json.dumps(doc))
    before = graph_path.read_bytes()
    refused = invoke("graph", "import", str(new_file), "--site", "test", "--maps", str(maps))
    assert refused.exit_code != 0 and "dangling-edge" in refused.stderr
    assert graph_path.read_bytes() == before


def test_bench_route_quick_smoke():
    """The command end to end: a quick run prints its figures as one JSON object."""
    out = subprocess.run([sys.executable, "-m", "cli.main", "bench", "route", "--quick",
                          "--json"], capture_output=True, text=True, timeout=120, check=True)
    figures = json.loads(out.stdout)
    assert figures["nodes_1k"] > 900 and figures["nodes_10k"] > 9000
    assert 0 < figures["p50_ms_1k"] < 1000 and 0 < figures["p50_ms_10k"] < 1000
