"""`citynav mission --mcap FILE`: the mission's recording written as MCAP and read back. The
mission itself is stood in for (the hand-made telemetry published tick by tick), so no
simulation runs here; the lead's mission tests run the real loop."""

import json

from mcap.reader import make_reader
from typer.testing import CliRunner

import cli.mission_command as mission_command
from app.autonomy.mission_runner import TickFrame
from cli.main import app
from tests.app.telemetry_sample import EVENTS, sample_rows


def fake_run(site_name, maps, goals, navigator, fast, seed=0, publishers=()):
    """What run_headless does to its publishers, on the sample telemetry."""
    for event in EVENTS:
        for p in publishers:
            p.event(event)
    for row in sample_rows():
        frame = TickFrame(float(row[0]), row, None, None, None, None, None, None, None, None,
                          navigator, "running", {})
        for p in publishers:
            p.tick(frame)
    return {"site": site_name, "state": "succeeded", "reason": "all 1 goals reached",
            "navigator": navigator, "distance_m": 3.0}


def test_mission_writes_its_recording_as_mcap(tmp_path, monkeypatch):
    monkeypatch.setattr(mission_command, "run_headless", fake_run)
    out = tmp_path / "runs" / "mission.mcap"
    result = CliRunner().invoke(app, ["mission", "--site", "default", "--goals", "3",
                                      "--mcap", str(out), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["mcap"] == str(out)
    with out.open("rb") as f:
        reader = make_reader(f)
        topics = [(c.topic, json.loads(m.data)) for _, c, m in reader.iter_messages()]
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    assert sum(t == "/cmd_vel" for t, _ in topics) == 5
    cmd = [m for t, m in topics if t == "/cmd_vel"][1]
    assert cmd["twist"]["linear"]["x"] == 1.23 and cmd["header"]["frame_id"] == "base_link"
    assert [m["name"] for t, m in topics if t == "/events"] == ["start", "replan",
                                                              "goal_reached"]
    stats = next(m for t, m in topics if t == "/statistics")
    assert stats["distance_m"] == 3.0 and stats["replans"] == 1
    assert metadata["mission"]["site"] == "default"
    assert metadata["mission"]["goals"] == "3"


def test_mission_without_mcap_publishes_nothing_extra(monkeypatch):
    seen = []

    def run(*args, publishers=(), **kwargs):
        seen.append(publishers)
        return {"site": "default", "state": "succeeded"}

    monkeypatch.setattr(mission_command, "run_headless", run)
    result = CliRunner().invoke(app, ["mission", "--site", "default", "--goals", "3"])
    assert result.exit_code == 0, result.output
    assert seen == [()]
