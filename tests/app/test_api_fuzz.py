"""Schemathesis against the running service: requests generated from the OpenAPI spec, valid
and malformed, for every operation, each answer checked by every schemathesis check (no 5xx,
status codes and bodies as the spec declares them, malformed requests refused, well-formed
ones accepted, `Allow` on 405, ...), with the settings of tests/app/schemathesis.toml.

The service runs in uvicorn (a thread) on a tmp maps folder; the generated requests really
edit its graphs and missions, which is the point (they must fail cleanly or succeed).
"""

import threading
import time
from pathlib import Path

import pytest
import uvicorn
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis.errors import Unsatisfiable

from app.main import create_app
from tests.navsite import free_port, service_settings

schemathesis = pytest.importorskip("schemathesis")

EXAMPLES = 10  # per operation and mode: about 500 requests, within seconds
CONFIG = Path(__file__).with_name("schemathesis.toml")


def serve(tmp_path, **overrides):
    port = free_port()
    server = uvicorn.Server(uvicorn.Config(create_app(service_settings(tmp_path, **overrides)),
                                           host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.time() + 20
    while not server.started and time.time() < deadline:
        time.sleep(0.05)
    return server, thread, f"http://127.0.0.1:{port}"


@pytest.fixture
def api_url(tmp_path):
    server, thread, url = serve(tmp_path)
    yield url
    server.should_exit = True
    thread.join(timeout=10)


def fuzz(operation, mode, api_url: str, failures: list[str], headers: dict | None = None) -> int:
    """Send up to EXAMPLES generated requests for one operation, each answer validated; record
    every failed check. Returns how many requests were sent."""
    sent = 0

    @settings(max_examples=EXAMPLES, deadline=None, database=None,
              phases=[Phase.explicit, Phase.generate], suppress_health_check=list(HealthCheck))
    @given(case=operation.as_strategy(generation_mode=mode))
    def run(case):
        nonlocal sent
        sent += 1
        try:
            case.call_and_validate(base_url=api_url, headers=headers, timeout=30)
        except AssertionError as err:  # schemathesis' failures are AssertionErrors
            failures.append(f"{operation.label} ({mode.value}): {str(err)[:600]}")

    try:
        run()
    except Unsatisfiable:  # nothing to make malformed (no parameters, no body)
        assert mode == schemathesis.GenerationMode.NEGATIVE
    return sent


def fuzz_all(api_url: str, headers: dict | None = None) -> tuple[int, list[str]]:
    config = schemathesis.config.SchemathesisConfig.from_path(CONFIG)
    schema = schemathesis.openapi.from_url(f"{api_url}/openapi.json", config=config)
    operations = [result.ok() for result in schema.get_all_operations()]
    assert len(operations) >= 20
    failures: list[str] = []
    sent = sum(fuzz(operation, mode, api_url, failures, headers) for operation in operations
               for mode in (schemathesis.GenerationMode.POSITIVE,
                            schemathesis.GenerationMode.NEGATIVE))
    return sent, failures


def test_every_check_passes_on_generated_requests(api_url):
    sent, failures = fuzz_all(api_url)
    assert sent >= 400
    assert not failures, "\n".join(failures[:10])


def test_every_check_passes_when_changes_need_the_token(tmp_path):
    """Exposed: the spec declares the token on the changes (and 401 there); with it given, the
    same checks hold."""
    server, thread, url = serve(tmp_path, host="0.0.0.0", token="s3cret")
    try:
        sent, failures = fuzz_all(url, headers={"Authorization": "Bearer s3cret"})
    finally:
        server.should_exit = True
        thread.join(timeout=10)
    assert sent >= 400
    assert not failures, "\n".join(failures[:10])
