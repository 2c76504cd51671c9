"""Schemathesis against the running service: requests generated from the OpenAPI spec, valid
and malformed, for every operation; none may get a 5xx answer.

The service runs in uvicorn (a thread) on a tmp maps folder; the generated requests really
edit its graphs and missions, which is the point (they must fail cleanly or succeed).
"""

import threading
import time

import pytest
import uvicorn
from hypothesis import HealthCheck, Phase, given, settings

from app.main import create_app
from tests.navsite import free_port, service_settings

schemathesis = pytest.importorskip("schemathesis")

EXAMPLES = 12  # per operation and mode: keeps the whole run within seconds


@pytest.fixture
def api_url(tmp_path):
    port = free_port()
    server = uvicorn.Server(uvicorn.Config(create_app(service_settings(tmp_path)),
                                           host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.time() + 20
    while not server.started and time.time() < deadline:
        time.sleep(0.05)
    yield f"http://127.0.0.1:{port}"
    server.should_exit = True
    thread.join(timeout=10)


def fuzz(operation, mode, api_url: str, failures: list[str]) -> None:
    """Send EXAMPLES generated requests for one operation; record every 5xx answer."""
    @settings(max_examples=EXAMPLES, deadline=None, database=None,
              phases=[Phase.explicit, Phase.generate], suppress_health_check=list(HealthCheck))
    @given(case=operation.as_strategy(generation_mode=mode))
    def run(case):
        response = case.call(base_url=api_url, timeout=30)
        if response.status_code >= 500:
            failures.append(f"{operation.label} ({mode.value}): {response.status_code} for "
                            f"{case.path_parameters} {case.query} {str(case.body)[:200]}: "
                            f"{response.text[:300]}")

    run()


def test_no_request_gets_a_server_error(api_url):
    schema = schemathesis.openapi.from_url(f"{api_url}/openapi.json")
    failures: list[str] = []
    operations = [result.ok() for result in schema.get_all_operations()]
    assert len(operations) >= 20
    for operation in operations:
        for mode in (schemathesis.GenerationMode.POSITIVE, schemathesis.GenerationMode.NEGATIVE):
            fuzz(operation, mode, api_url, failures)
    assert not failures, "\n".join(failures[:20])
