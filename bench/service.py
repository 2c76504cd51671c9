"""`citynav bench api`: the REST service's latency while a mission runs on the robot.

The service (the same app `citynav serve` runs, with its mission worker, in real time) serves
on a local port; a mission to the Hill park (145 m) is queued and, once it runs, a client
polls what an operator's dashboard polls (the mission, the mission list, its events, the
site, a route) for `seconds`. Latency is the client's wall-clock per request.
"""

import tempfile
import threading
import time
from pathlib import Path

import httpx
import numpy as np
import uvicorn

from app.main import create_app
from app.services import Services
from app.settings import Settings


def run_api_bench(maps: Path | None, seconds: float = 30.0, port: int = 8765) -> dict:
    given = {"maps": maps} if maps else {}
    with tempfile.TemporaryDirectory() as data:
        services = Services.create(Settings(data_dir=Path(data), _env_file=None, **given))
        services.start()
        server = uvicorn.Server(uvicorn.Config(create_app(services=services), port=port,
                                               log_level="warning"))
        thread = threading.Thread(target=server.run, daemon=True)
        thread.start()
        try:
            return _measure(f"http://127.0.0.1:{port}/api", seconds)
        finally:
            server.should_exit = True
            thread.join(10)
            services.close()


def _measure(base: str, seconds: float) -> dict:
    with httpx.Client(base_url=base, timeout=10.0) as client:
        _wait(lambda: _ok(client, "/sites"), 60)
        mid = client.post("/missions", json={"site": "default",
                                             "goals": [{"name": "Hill park"}]}).json()["id"]
        _wait(lambda: client.get(f"/missions/{mid}").json()["summary"].get("progress"), 120)
        requests = (("GET", f"/missions/{mid}", None), ("GET", "/missions", None),
                    ("GET", f"/missions/{mid}/events", None), ("GET", "/sites/default", None),
                    ("POST", "/sites/default/routes", {"goal": {"name": "Bakery"}}))
        latencies, start, k = [], time.perf_counter(), 0
        first_t = client.get(f"/missions/{mid}").json()["summary"]["progress"]["t"]
        while time.perf_counter() - start < seconds:
            method, path, body = requests[k % len(requests)]
            tic = time.perf_counter()
            answer = client.request(method, path, json=body)
            latencies.append((time.perf_counter() - tic) * 1e3)
            answer.raise_for_status()
            k += 1
            time.sleep(0.02)
        wall = time.perf_counter() - start
        last = client.get(f"/missions/{mid}").json()
        sim = last["summary"].get("progress", {}).get("t", first_t) - first_t
    ms = np.array(latencies)
    return {"requests": len(ms), "latency_ms_p50": round(float(np.percentile(ms, 50)), 1),
            "latency_ms_p95": round(float(np.percentile(ms, 95)), 1),
            "latency_ms_max": round(float(ms.max()), 1), "mission_state": last["state"],
            "mission_realtime_factor": round(sim / wall, 2), "seconds": round(wall, 1)}


def _ok(client: httpx.Client, path: str) -> bool:
    try:
        return client.get(path).status_code == 200
    except httpx.HTTPError:
        return False


def _wait(predicate, timeout: float):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if value := predicate():
            return value
        time.sleep(0.2)
    raise TimeoutError(f"the service did not get there in {timeout:.0f} s")
