"""Missions executed by the service: the worker, its controls, and a service killed mid-way."""

import os
import signal
import subprocess
import sys
import time

import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.autonomy.telemetry import COLUMNS
from app.main import create_app
from app.services import Services
from app.settings import Settings
from sim.site import default_maps_dir
from tests.navsite import free_port

pytestmark = pytest.mark.slow


def settings(tmp_path, **overrides) -> Settings:
    return Settings(maps=default_maps_dir(), data_dir=tmp_path / "data", _env_file=None,
                    **overrides)


def wait_for(predicate, timeout: float, every: float = 0.2):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(every)
    raise AssertionError(f"not within {timeout} s")


def speeds(client: TestClient, mission_id: int) -> tuple[np.ndarray, np.ndarray]:
    telemetry = client.get(f"/api/missions/{mission_id}/telemetry",
                           params={"max_rows": 100000}).json()
    if not telemetry["rows"]:  # nothing flushed yet
        return np.zeros(0), np.zeros(0)
    rows = np.array([[np.nan if v is None else v for v in r] for r in telemetry["rows"]])
    col = {name: rows[:, i] for i, name in enumerate(telemetry["columns"])}
    return col["t"], np.hypot(col["true_vx"], col["true_vy"])


def test_pause_resume_and_cancel_through_the_api(tmp_path):
    with TestClient(create_app(settings(tmp_path, realtime_missions=False))) as client:
        mission = client.post("/api/missions", json={
            "site": "default", "goals": [{"name": "Plaza lawn"}, {"name": "Bakery"}]}).json()
        mid = mission["id"]

        def state() -> str:
            return client.get(f"/api/missions/{mid}").json()["state"]

        wait_for(lambda: state() == "running", 60)
        wait_for(lambda: len(speeds(client, mid)[0]) > 60 and speeds(client, mid)[1][-1] > 0.8,
                 180)
        paused = client.post(f"/api/missions/{mid}/pause")
        assert paused.status_code == 200 and paused.json()["state"] == "paused"
        assert client.post(f"/api/missions/{mid}/pause").status_code == 409  # not running
        t_pause = speeds(client, mid)[0][-1]
        # Paused: the robot stands (the loop keeps simulating, at zero command)
        wait_for(lambda: speeds(client, mid)[0][-1] > t_pause + 4.0, 60)
        t, v = speeds(client, mid)
        assert v[(t > t_pause + 2.0)].max() < 0.15
        assert client.post(f"/api/missions/{mid}/resume").json()["state"] == "running"
        wait_for(lambda: speeds(client, mid)[1][-1] > 0.5, 90)
        cancelled = client.post(f"/api/missions/{mid}/cancel").json()
        assert cancelled["state"] == "cancelled"
        kinds = [e["kind"] for e in client.get(f"/api/missions/{mid}/events").json()]
        assert "localized" in kinds and "route" in kinds
        # The worker ends the loop and leaves the summary with the cancelled mission
        wait_for(lambda: "distance_m" in client.get(f"/api/missions/{mid}").json()["summary"],
                 30)
        assert client.get(f"/api/missions/{mid}").json()["state"] == "cancelled"


def test_a_service_killed_during_a_mission_shows_it_interrupted_after_restart(tmp_path):
    port, viewer = free_port(), free_port()
    env = {**os.environ, "CITYNAV_DATA_DIR": str(tmp_path / "data")}
    service = subprocess.Popen(
        [sys.executable, "-m", "cli.main", "serve", "--port", str(port), "--viewer-port",
         str(viewer)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        base = f"http://127.0.0.1:{port}/api"
        wait_for(lambda: _answers(f"{base}/sites"), 90, 0.5)
        mid = httpx.post(f"{base}/missions", json={
            "site": "default", "goals": [{"name": "Bakery"}]}).json()["id"]
        wait_for(lambda: httpx.get(f"{base}/missions/{mid}/telemetry").json()["count"] >= 30,
                 120, 0.5)
        flushed = httpx.get(f"{base}/missions/{mid}/telemetry").json()["count"]
    finally:
        service.send_signal(signal.SIGKILL)
        service.wait(10)
    services = Services.create(settings(tmp_path, run_missions=False))
    try:
        mission = services.store.get_mission(mid)
        assert mission.state == "interrupted"
        columns, rows = services.store.telemetry(mid)
        assert columns == list(COLUMNS) and len(rows) >= flushed
        assert np.all(np.diff(rows[:, 0]) > 0)  # in order, no chunk twice
    finally:
        services.close()


def _answers(url: str) -> bool:
    try:
        return httpx.get(url, timeout=1.0).status_code == 200
    except httpx.HTTPError:
        return False
