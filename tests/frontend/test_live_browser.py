"""A whole mission followed in a headless chromium, with every other host refused: two goals
clicked in the 3D view of the default site, **Start mission**, the robot moving in the scene
(its base frame's pose, as the live view places it from the loop), Pause (it stands) and
Resume, the end told as a notification, then the mission's review page with its plots drawn.

The service runs as `citynav serve` runs it (uvicorn in a thread, the viser view, the mission
worker), on the repo's default site, missions as fast as the machine allows. The two goals,
Plaza fountain (node 59) and node 61 west of it, are 23 m of route from the spawn.
"""

import math
import time
from pathlib import Path
from urllib.parse import urlsplit

import httpx
import numpy as np
import pytest

from app.api.routes.review import PLOTS
from app.main import create_app
from app.mission_states import FINAL
from app.services import Services
from app.settings import Settings
from frontend.view import DashboardView
from tests import pinhole
from tests.navsite import free_port, serving

pytestmark = [pytest.mark.browser, pytest.mark.slow]
playwright_api = pytest.importorskip("playwright.sync_api")

REPO_MAPS = Path(__file__).resolve().parents[2] / "maps"
LOCAL_HOSTS = {"127.0.0.1", "localhost"}
VIEWPORT = (1280, 800)
LOOK_AT = np.array([-26.0, 1.0, 0.0])
CAMERA = np.array([-26.0, -24.0, 30.0])
FOV = math.radians(75.0)  # viser's default vertical field of view
GOALS = {59: (-27.5, 5.5), 61: (-33.5, 0.0)}  # node -> where to click (on the node)


def to_pixel(point) -> tuple[float, float]:
    return pinhole.to_pixel(point, CAMERA, LOOK_AT, VIEWPORT, FOV)


@pytest.fixture
def dashboard(tmp_path):
    if not (REPO_MAPS / "default" / "graph.geojson").is_file():
        pytest.skip("the default site is not generated yet")
    services = Services.create(Settings(maps=REPO_MAPS, data_dir=tmp_path, run_missions=True,
                                        realtime_missions=False, _env_file=None))
    view = DashboardView(services, "default", port=free_port(), environment_map=False)
    with serving(create_app(services=services)) as url:
        services.start()
        yield view, url
    view.stop()
    services.close()


def test_mission_clicked_started_followed_and_reviewed(browser, dashboard):
    view, api = dashboard
    outside: list[str] = []

    def route(request_route):
        url = request_route.request.url
        if urlsplit(url).hostname in LOCAL_HOSTS or url.startswith(("data:", "blob:")):
            request_route.continue_()
        else:
            outside.append(url)
            request_route.abort()

    page = browser.new_page(viewport={"width": VIEWPORT[0], "height": VIEWPORT[1]})
    page.route("**/*", route)
    camera, look_at = (",".join(f"{c:g}" for c in v) for v in (CAMERA, LOOK_AT))
    page.goto(f"{view.url}?initialCameraPosition={camera}&initialCameraLookAt={look_at}")
    page.wait_for_selector("canvas", timeout=60_000)
    page.get_by_text("Connected").wait_for(timeout=60_000)
    page.get_by_text("nodes,").wait_for(timeout=60_000)  # the site panel: the scene is sent
    page.wait_for_timeout(1500)

    # Two goals clicked, then Start
    for k, (x, y) in enumerate(GOALS.values()):
        px, py = to_pixel((x, y, view.scene.ground_z(x, y)))
        assert 0 < px < 0.6 * VIEWPORT[0] and 0 < py < VIEWPORT[1]  # left of the panel
        page.mouse.click(px, py)
        page.get_by_text(f"(not started), {k + 1} goal(s)").wait_for(timeout=20_000)
    assert [g["node"] for g in view.controls.draft.goals] == list(GOALS)
    base = next(f for f in view.scene.bodies.values() if f.name == "/robot/base")
    spawn = np.array(base.position, dtype=float)
    page.get_by_role("button", name="Start mission").click()
    mission_id = None
    deadline = time.time() + 20
    while mission_id is None and time.time() < deadline:
        mission_id = view.mission_id
        time.sleep(0.1)
    assert mission_id is not None

    # The robot moves in the scene; the panel follows
    moved, deadline = 0.0, time.time() + 120
    while moved < 2.0 and time.time() < deadline:
        moved = float(np.linalg.norm(np.array(base.position, dtype=float)[:2] - spawn[:2]))
        time.sleep(0.5)
    assert moved >= 2.0, "the robot's base did not move in the scene"
    assert view.live.estimate.visible
    page.get_by_text("Navigator: planner").wait_for(timeout=20_000)

    # Pause: the robot stands (the loop goes on); Resume: it drives on
    page.get_by_role("button", name="Pause").click()
    page.get_by_text(f"Mission {mission_id} (paused)").first.wait_for(timeout=20_000)
    assert httpx.get(f"{api}/api/missions/{mission_id}").json()["state"] == "paused"
    page.wait_for_timeout(2000)  # it brakes
    held = np.array(base.position, dtype=float)
    page.wait_for_timeout(2000)
    assert np.linalg.norm(np.array(base.position, dtype=float)[:2] - held[:2]) < 0.3
    page.get_by_role("button", name="Resume").click()
    page.get_by_text(f"Mission {mission_id} (running)").first.wait_for(timeout=20_000)

    # The end: a notification, the store's final state
    page.get_by_text("Mission succeeded").wait_for(timeout=150_000)
    final, deadline = {s.value for s in FINAL}, time.time() + 30
    mission = httpx.get(f"{api}/api/missions/{mission_id}").json()
    while mission["state"] not in final and time.time() < deadline:  # the worker finishes it
        time.sleep(0.2)
        mission = httpx.get(f"{api}/api/missions/{mission_id}").json()
    assert mission["state"] == "succeeded", mission["summary"].get("reason")
    assert np.linalg.norm(np.array(base.position)[:2] - GOALS[61]) < 2.0

    # The review page, every plot drawn
    page.goto(f"{api}/missions/{mission_id}/review")
    for plot_id, _, _ in PLOTS:
        page.wait_for_selector(f"#{plot_id} .main-svg", timeout=60_000)
    page.close()
    assert outside == []
