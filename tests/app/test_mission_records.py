"""Statistics kept with a mission and served by the API; the MCAP recording read back with the
`mcap` reader. Telemetry is the hand-made sample of tests/app/telemetry_sample.py, put in the
store directly (no simulation)."""

import io
import json

import numpy as np
import pytest
from fastapi.testclient import TestClient
from mcap.reader import make_reader

from app.autonomy.mission_runner import TickFrame
from app.autonomy.mission_statistics import robot_mass
from app.autonomy.telemetry import COLUMNS
from app.main import create_app
from app.mcap_export import TOPICS
from app.mission_records import MemoryRecorder, record_statistics
from app.mission_states import MissionState
from app.mission_worker import StoreRecorder
from app.store import Store
from tests.app.telemetry_sample import EVENTS, MG, sample_rows, store_finished_mission
from tests.navsite import service_settings


@pytest.fixture
def client(tmp_path):
    with TestClient(create_app(service_settings(tmp_path))) as c:
        yield c


def store_of(client) -> Store:
    return client.app.state.services.store


def test_store_keeps_statistics_apart_from_the_mission(tmp_path):
    store = Store(f"sqlite:///{tmp_path / 'db.sqlite'}")
    mission_id = store_finished_mission(store)
    assert store.statistics(mission_id) is None
    kept = record_statistics(store, mission_id)
    assert store.statistics(mission_id) == kept
    headline = store.statistics_headlines([mission_id, 999])
    assert list(headline) == [mission_id]
    assert headline[mission_id]["distance_m"] == pytest.approx(3.0)
    assert headline[mission_id]["replans"] == 1
    assert "heat_map" not in store.get_mission(mission_id).summary  # not in the mission row
    store.close()
    reopened = Store(f"sqlite:///{tmp_path / 'db.sqlite'}")  # survives a restart
    assert reopened.statistics(mission_id) == kept
    reopened.close()


def test_statistics_endpoint_of_a_finished_mission(client):
    mission_id = store_finished_mission(store_of(client))
    answer = client.get(f"/api/missions/{mission_id}/statistics")
    assert answer.status_code == 200
    s = answer.json()
    assert (s["mission_id"], s["state"], s["partial"]) == (mission_id, "succeeded", False)
    assert s["stored"] is True  # an ended mission's statistics are kept once computed
    assert s["samples"] == 5 and s["distance_m"] == pytest.approx(3.0)
    assert s["mass_kg"] == pytest.approx(robot_mass(), abs=1e-3)
    # COT with the robot's own mass: the sample's 0.25 was for 50 kg
    assert s["cot_mech"] == pytest.approx(0.25 * 50.0 / robot_mass(), abs=1e-3)
    assert s["heat_map"]["counts"] == [[3, 1, 0], [0, 0, 1]]
    assert [e["kind"] for e in s["events"]] == ["created", "state", "start", "replan",
                                                "goal_reached", "state"]
    assert s["events"][0]["t"] is None  # the store's own events carry no mission time
    assert s["replans"] == 1
    assert store_of(client).statistics(mission_id) is not None


def test_statistics_of_a_running_mission_are_partial_and_not_kept(client):
    store = store_of(client)
    mission_id = store_finished_mission(store, state="running")
    s = client.get(f"/api/missions/{mission_id}/statistics").json()
    assert (s["state"], s["partial"], s["stored"]) == ("running", True, False)
    assert s["samples"] == 5
    assert store.statistics(mission_id) is None


def test_statistics_of_a_queued_mission_are_empty(client):
    made = client.post("/api/missions", json={"site": "test", "goals": [{"node": 3}]}).json()
    s = client.get(f"/api/missions/{made['id']}/statistics").json()
    assert (s["state"], s["partial"], s["samples"], s["avg_speed_mps"]) == (
        "queued", True, 0, None)


def test_statistics_and_mcap_of_an_unknown_mission_are_404(client):
    assert client.get("/api/missions/999/statistics").status_code == 404
    assert client.get("/api/missions/999/mcap").status_code == 404


def read_mcap(data: bytes):
    reader = make_reader(io.BytesIO(data))
    messages = [(channel.topic, schema.name, json.loads(message.data), message.log_time)
                for schema, channel, message in reader.iter_messages()]
    return reader, messages


def test_mcap_of_a_stored_mission_reads_back(client):
    mission_id = store_finished_mission(store_of(client))
    answer = client.get(f"/api/missions/{mission_id}/mcap")
    assert answer.status_code == 200
    assert answer.headers["content-type"] == "application/octet-stream"
    assert f"mission-{mission_id}.mcap" in answer.headers["content-disposition"]
    reader, messages = read_mcap(answer.content)
    counts = {}
    for topic, _, _, _ in messages:
        counts[topic] = counts.get(topic, 0) + 1
    assert counts == {"/tf": 5, "/robot/pose": 5, "/robot/pose_estimate": 4,
                      "/robot/velocity": 5, "/cmd_vel": 5, "/joint_states": 5,
                      "/robot/state": 5, "/route/waypoints": 4, "/events": 6,
                      "/statistics": 1}
    summary = reader.get_summary()
    schemas = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()}
    assert schemas == TOPICS
    assert all(c.message_encoding == "json" for c in summary.channels.values())
    assert summary.schemas[1].encoding == "jsonschema"
    # a decoded value: tick 3's pose (x 1.6, yaw pi - 0.05), timed from the mission's start
    started = store_of(client).get_mission(mission_id).started_at.timestamp()
    poses = [(m, t) for topic, _, m, t in messages if topic == "/robot/pose"]
    pose, log_time = poses[3]
    assert pose["frame_id"] == "map"
    assert pose["pose"]["position"]["x"] == pytest.approx(1.6, abs=1e-6)
    assert pose["pose"]["orientation"]["z"] == pytest.approx(np.sin((np.pi - 0.05) / 2),
                                                             abs=1e-6)
    assert log_time / 1e9 == pytest.approx(started + 0.3, abs=1e-3)
    joints = [m for topic, _, m, _ in messages if topic == "/joint_states"][2]
    assert joints["name"][0] == "LF_HAA" and joints["effort"][15] == 15.0
    replan = next(m for topic, _, m, _ in messages if topic == "/events"
                  and m["name"] == "replan")
    assert replan["level"] == 3  # WARNING
    stats = next(m for topic, _, m, _ in messages if topic == "/statistics")
    assert stats["distance_m"] == pytest.approx(3.0)
    metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    assert metadata["mission"]["site"] == "test"
    assert "not recorded" in metadata["mission"]["lidar"]


def frame(row: np.ndarray, t: float) -> TickFrame:
    return TickFrame(t, row, np.eye(4), None, None, None, np.zeros((0, 2)), None, None, None,
                     "planner", "running", {})


def test_memory_recorder_writes_what_the_cli_exports(tmp_path):
    recorder = MemoryRecorder()
    rows = sample_rows()
    for row in rows:
        recorder.tick(frame(row, row[0]))
    for e in EVENTS:
        recorder.event(e)
    out = tmp_path / "run.mcap"
    with out.open("wb") as f:
        statistics = recorder.write_mcap(f, {"site": "test"})
    assert statistics["cot_mech"] == pytest.approx(0.25 * 50.0 / robot_mass(), abs=1e-3)
    _, messages = read_mcap(out.read_bytes())
    assert sum(topic == "/robot/state" for topic, *_ in messages) == 5
    states = [m for topic, _, m, _ in messages if topic == "/robot/state"]
    assert states[1]["power_w"] == pytest.approx(0.25 * MG * 1.05)
    assert states[2]["wheel_contact"]["LF"] == 0.0
    assert states[4]["loc_status"] == "DEGENERATE"
    assert [m["name"] for topic, _, m, _ in messages if topic == "/events"] == [
        "start", "replan", "goal_reached"]


def test_store_recorder_reports_the_share_of_the_leg_done(tmp_path):
    from app.autonomy.anchor_pursuit import RouteProgress

    store = Store(f"sqlite:///{tmp_path / 'db.sqlite'}")
    mission_id = store_finished_mission(store, state="running")
    recorder = StoreRecorder(store, mission_id)
    row = np.full(len(COLUMNS), np.nan)
    row[0], row[COLUMNS.index("goal_index")] = 0.0, 1.0
    fractions = []
    for remaining in (40.0, 30.0, 50.0, 10.0):  # a re-plan makes the leg 50 m long
        f = frame(row, 0.1)
        f.progress = RouteProgress(current_edge=None, next_node=2, next_index=1,
                                   distance_remaining_m=remaining, eta_s=5.0, finished=False)
        recorder.tick(f)
        fractions.append(recorder.progress["leg_fraction"])
    assert fractions == [0.0, 0.25, 0.0, 0.8]
    assert recorder.progress["goal_index"] == 1
    recorder.flush(1.0)
    assert store.get_mission(mission_id).summary["progress"]["leg_fraction"] == 0.8
    assert store.get_mission(mission_id).state == MissionState.RUNNING


def test_statistics_kept_twice_at_once_keep_one_row(tmp_path):
    import threading

    store = Store(f"sqlite:///{tmp_path / 'db.sqlite'}")
    mission_id = store_finished_mission(store)
    errors = []

    def keep():
        try:
            record_statistics(store, mission_id)
        except Exception as err:  # the test reports it below
            errors.append(err)

    threads = [threading.Thread(target=keep) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert store.statistics(mission_id)["samples"] == 5
