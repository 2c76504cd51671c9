"""The review page and the home page as HTML (the browser test draws them: tests/frontend/
test_review_browser.py); the assets they load come from the service."""

import re

import pytest
from fastapi.testclient import TestClient

from app.api.routes.review import PLOTS
from app.autonomy.telemetry import COLUMNS
from app.main import create_app
from app.mission_states import MissionState
from tests.app.telemetry_sample import drive_rows, store_finished_mission
from tests.navsite import service_settings


@pytest.fixture
def client(tmp_path):
    with TestClient(create_app(service_settings(tmp_path))) as c:
        yield c


def local_urls(page: str) -> list[str]:
    return re.findall(r'(?:src|href)="([^"]+)"', page)


def test_review_page_has_every_plot_and_local_scripts_only(client):
    mission_id = store_finished_mission(client.app.state.services.store)
    answer = client.get(f"/missions/{mission_id}/review")
    assert answer.status_code == 200
    page = answer.text
    for plot_id, _, _ in PLOTS:
        assert f'id="{plot_id}"' in page
    scripts = re.findall(r'<script src="([^"]+)"', page)
    assert scripts == ["/assets/plotly.min.js", "/assets/review.js"]
    assert "script-src 'self'" in answer.headers["content-security-policy"]
    for url in local_urls(page):
        if not url.startswith("data:"):
            assert url.startswith("/"), url
    plotly = client.get("/assets/plotly.min.js")
    assert plotly.status_code == 200 and len(plotly.content) > 1_000_000
    assert plotly.headers["content-type"].startswith("text/javascript")
    assert client.get("/assets/review.js").status_code == 200
    assert client.get("/assets/citynav.css").headers["content-type"].startswith("text/css")
    assert client.get("/assets/secrets.txt").status_code == 404


def test_review_data_carries_statistics_and_the_site_map(client):
    mission_id = store_finished_mission(client.app.state.services.store)
    data = client.get(f"/missions/{mission_id}/review/data").json()
    assert data["mission"]["state"] == "succeeded" and data["mission"]["partial"] is False
    assert data["statistics"]["distance_m"] == pytest.approx(3.0)
    assert [0.0, 0.0, 10.0, 0.0] in data["map"]["segments"]  # edges 1-2 and 2-1, drawn once
    assert len(data["map"]["segments"]) == 6  # the square, the diagonal, the dead end
    assert {n["goal"] for n in data["map"]["nodes"]} >= {"Cafe Corner", "Dead End"}
    assert data["map"]["buildings"] == [[3.0, 3.0, 7.0, 7.0]]  # the test world's house
    assert client.get("/missions/999/review/data").status_code == 404


def test_review_page_of_an_unknown_mission_is_404(client):
    answer = client.get("/missions/999/review")
    assert answer.status_code == 404 and "No mission 999" in answer.text


def test_review_compares_the_sites_missions(client):
    store = client.app.state.services.store
    first = store_finished_mission(store)
    second = store_finished_mission(store, state="failed")
    client.get(f"/api/missions/{first}/statistics")  # kept from then on
    page = client.get(f"/missions/{second}/review").text
    table = page[page.index("Compare missions"):]
    assert f"/missions/{first}/review" in table and f"/missions/{second}/review" in table
    assert "state-failed" in table and "3.0" in table  # first's distance from its statistics


def test_home_page_lists_missions_with_state_badges_and_review_links(client):
    store = client.app.state.services.store
    done = store_finished_mission(store)
    running = store.create_mission("test", [{"node": 2, "name": None, "requested": {"node": 2}}],
                                   {"length_m": 10.0})
    store.set_state(running.id, MissionState.RUNNING)
    store.append_telemetry(running.id, COLUMNS, drive_rows([(0, 0), (10, 0)])[:20])
    store.update_summary(running.id, {"progress": {"goal_index": 0, "leg_fraction": 0.5,
                                                   "distance_remaining_m": 5.0, "eta_s": 4.0}})
    answer = client.get("/")
    page = answer.text
    assert f"href='/missions/{done}/review'" in page
    assert f"href='/api/missions/{running.id}/mcap'" in page
    assert "badge state-succeeded" in page and "badge state-running" in page
    assert "width:50%" in page and "5 m" in page  # the running mission's progress
    assert 'href="/docs"' in page and '<script src="/assets/home.js">' in page
    assert "script-src 'self'" in answer.headers["content-security-policy"]
    assert "No missions yet" not in page
