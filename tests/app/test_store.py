"""The mission store: state machine, telemetry chunks, graph versions, across reopenings."""

import numpy as np
import pytest

from app.mission_states import MissionState
from app.store import InvalidTransition, Store, sha256


@pytest.fixture
def url(tmp_path) -> str:
    return f"sqlite:///{tmp_path / 'data' / 'store.db'}"


def test_state_machine_and_timestamps(url):
    store = Store(url)
    m = store.create_mission("test", [{"node": 1}], {"nodes": [1]})
    assert m.state == MissionState.QUEUED and m.started_at is None
    running = store.set_state(m.id, MissionState.RUNNING)
    assert running.started_at is not None and running.finished_at is None
    store.set_state(m.id, MissionState.PAUSED)
    done = store.set_state(m.id, MissionState.RUNNING)
    assert done.started_at == running.started_at
    done = store.set_state(m.id, MissionState.SUCCEEDED, summary={"cot": 0.2})
    assert done.finished_at is not None and done.summary == {"cot": 0.2}
    with pytest.raises(InvalidTransition):
        store.set_state(m.id, MissionState.RUNNING)
    with pytest.raises(KeyError):
        store.set_state(999, MissionState.RUNNING)
    assert [e.kind for e in store.events(m.id)] == ["created", "state", "state", "state", "state"]
    store.close()


def test_telemetry_round_trip_in_chunks(url):
    store = Store(url)
    m = store.create_mission("test", [], {})
    columns = ["t", "x", "y", "yaw", "vx"]
    t = np.arange(0, 20, 0.02)  # 50 Hz for 20 s in two 10 s chunks
    rows = np.stack([t, np.cos(t), np.sin(t), t * 0.1, np.full_like(t, 1.5)], axis=1)
    assert store.append_telemetry(m.id, columns, rows[:500]) == 0
    assert store.append_telemetry(m.id, columns, rows[500:]) == 1
    with pytest.raises(ValueError, match="columns changed"):
        store.append_telemetry(m.id, ["t", "x"], rows[:5, :2])
    with pytest.raises(ValueError):
        store.append_telemetry(m.id, columns, rows[:5, :3])
    store.close()
    names, back = Store(url).telemetry(m.id)  # reopened: it survives
    assert names == columns
    assert back.dtype == np.float32 and back.shape == rows.shape
    np.testing.assert_array_equal(back, rows.astype(np.float32))


def test_telemetry_is_compact_for_long_missions(url):
    """30 min at 50 Hz, 20 channels of smooth signals: well under 4 bytes a value."""
    store = Store(url)
    m = store.create_mission("test", [], {})
    t = np.arange(0, 1800, 0.02)
    channels = [t] + [np.round(np.sin(t * (k + 1) * 0.01), 3) for k in range(19)]
    rows = np.stack(channels, axis=1)
    for start in range(0, len(rows), 500):
        store.append_telemetry(m.id, [f"c{k}" for k in range(20)], rows[start:start + 500])
    with store.engine.connect() as conn:
        stored = conn.exec_driver_sql("SELECT SUM(LENGTH(data)) FROM telemetry_chunks").scalar()
    assert stored < 0.75 * rows.size * 4
    assert store.telemetry(m.id)[1].shape == (90_000, 20)


def test_graph_versions_are_numbered_and_pruned(url):
    store = Store(url)
    for k in range(5):
        store.add_graph_version("test", f"graph {k}".encode(), f"edit {k}", keep=3)
    versions = store.graph_versions("test")
    assert [v.version for v in versions] == [5, 4, 3]
    assert store.graph_version_content("test", 4) == b"graph 3"
    assert versions[0].sha256 == sha256(b"graph 4")
    assert store.graph_version_content("test", 1) is None
    assert store.graph_versions("other") == []


def test_interrupt_active_marks_running_and_paused(url):
    store = Store(url)
    a = store.create_mission("test", [], {})
    b = store.create_mission("test", [], {})
    c = store.create_mission("test", [], {})
    store.set_state(a.id, MissionState.RUNNING)
    store.set_state(b.id, MissionState.RUNNING)
    store.set_state(b.id, MissionState.PAUSED)
    assert sorted(Store(url).interrupt_active()) == [a.id, b.id]
    states = {m.id: m.state for m in store.list_missions()[0]}
    assert states == {a.id: MissionState.INTERRUPTED, b.id: MissionState.INTERRUPTED,
                      c.id: MissionState.QUEUED}
