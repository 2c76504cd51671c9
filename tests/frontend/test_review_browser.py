"""The review page and the home page in a headless chromium with every other host refused: the
plots are drawn (plotly's .main-svg in each container) from scripts the service serves, and the
home page follows a mission's state as it changes. Telemetry is put in the store directly (no
simulation)."""

from urllib.parse import urlsplit

import pytest

from app.api.routes.review import PLOTS
from app.autonomy.telemetry import COLUMNS
from app.main import create_app
from app.mission_states import MissionState
from tests.app.telemetry_sample import EVENTS, drive_rows
from tests.navsite import service_settings, serving

pytestmark = pytest.mark.browser
playwright_api = pytest.importorskip("playwright.sync_api")

LOCAL_HOSTS = {"127.0.0.1", "localhost"}
GOAL = {"node": 3, "x": 10.0, "y": 10.0, "snap_m": 0.0, "name": "Cafe Corner",
        "requested": {"node": 3}}


@pytest.fixture(scope="module")
def service(tmp_path_factory):
    app = create_app(service_settings(tmp_path_factory.mktemp("review")))
    with serving(app) as url:
        yield url, app.state.services.store


class OfflinePage:
    """A page whose requests to other hosts are refused and recorded, its errors kept."""

    def __init__(self, browser):
        self.page = browser.new_page(viewport={"width": 1400, "height": 900})
        self.outside: list[str] = []
        self.errors: list[str] = []
        self.page.route("**/*", self._route)
        self.page.on("pageerror", lambda err: self.errors.append(str(err)))
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))

    def _route(self, route):
        url = route.request.url
        if urlsplit(url).hostname in LOCAL_HOSTS or url.startswith("data:"):
            route.continue_()
        else:
            self.outside.append(url)
            route.abort()


def finished_mission(store) -> int:
    points = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]
    mission = store.create_mission("test", [GOAL], {"points": [list(p) for p in points],
                                                    "length_m": 20.0})
    store.set_state(mission.id, MissionState.RUNNING)
    store.append_telemetry(mission.id, COLUMNS, drive_rows(points))
    for e in EVENTS:
        store.add_event(mission.id, e.kind, e.message, t=e.t * 40)
    store.set_state(mission.id, MissionState.SUCCEEDED, "all 1 goals reached")
    return mission.id


def test_review_page_draws_every_plot_offline(browser, service):
    url, store = service
    mission_id = finished_mission(store)
    offline = OfflinePage(browser)
    page = offline.page
    page.goto(f"{url}/missions/{mission_id}/review")
    for plot_id, _, _ in PLOTS:
        page.wait_for_selector(f"#{plot_id} .main-svg", timeout=60_000)
    assert page.locator("#plot-path .scatterlayer .trace").count() >= 4  # graph, goals, route, path
    assert page.locator("#plot-heat .heatmaplayer image, #plot-heat .hm").count() >= 1
    assert page.locator("#plot-speed-hist .bars .point").count() >= 3
    assert page.locator("#cards .card").count() == 10
    assert page.locator("#event-table tbody tr").count() == 6  # created, state, 3 timed, state
    assert page.locator("#partial").is_hidden()
    page.close()
    assert offline.outside == []
    assert offline.errors == []


def test_home_page_follows_mission_states_live(browser, service):
    url, store = service
    offline = OfflinePage(browser)
    page = offline.page
    page.goto(f"{url}/")
    mission = store.create_mission("test", [GOAL], {"length_m": 20.0})
    row = page.locator(f"#missions tr[data-id='{mission.id}']")
    row.locator(".state-queued").wait_for(timeout=20_000)  # appears by polling
    store.set_state(mission.id, MissionState.RUNNING)
    store.update_summary(mission.id, {"progress": {"goal_index": 0, "leg_fraction": 0.25,
                                                   "distance_remaining_m": 15.0, "eta_s": 10.0}})
    row.locator(".state-running").wait_for(timeout=20_000)
    assert "15 m" in row.locator(".progress-text").inner_text()
    store.set_state(mission.id, MissionState.SUCCEEDED, "done", {"goals_reached": 1})
    row.locator(".state-succeeded").wait_for(timeout=20_000)
    page.locator(f"#missions a[href='/missions/{mission.id}/review']").first.click()
    page.wait_for_selector("#plot-speed .main-svg", timeout=60_000)
    page.close()
    assert offline.outside == []
    assert offline.errors == []
