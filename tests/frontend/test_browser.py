"""The dashboard in a headless chromium: the twin renders, a click on the ground becomes a goal
that Start turns into a mission the service reports, and an authored node and edge survive a
reload.

The whole dashboard runs here as `citynav serve` runs it: uvicorn (in a thread) and the viser
view sharing one set of services, on the test site (tests/navsite.py). The camera is placed
through viser's URL parameters, so the test knows where each pixel's ray meets the ground.
Chromium renders WebGL in software here (no GPU); the environment-map lighting, which costs
seconds of CPU per page in software, is left off.
"""

import io
import math
import threading
import time

import httpx
import numpy as np
import pytest
import uvicorn

from app.main import create_app
from app.services import Services
from frontend.scene import NODE_LIFT
from frontend.view import DashboardView
from tests import pinhole
from tests.navsite import free_port, service_settings

pytestmark = pytest.mark.browser
playwright_api = pytest.importorskip("playwright.sync_api")

VIEWPORT = (960, 600)
CAMERA = np.array([12.0, -30.0, 25.0])
LOOK_AT = np.array([12.0, -4.0, 0.0])  # open ground, 4.5 m from node 2 (10, 0)
FOV = math.radians(75.0)  # viser's default vertical field of view


def pixel_ray(px: float, py: float) -> tuple[np.ndarray, np.ndarray]:
    """The view ray through a pixel, for a pinhole camera at CAMERA looking at LOOK_AT."""
    forward = (LOOK_AT - CAMERA) / np.linalg.norm(LOOK_AT - CAMERA)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    w, h = VIEWPORT
    t = math.tan(FOV / 2)
    direction = forward + (2 * px / w - 1) * t * w / h * right + (1 - 2 * py / h) * t * up
    return CAMERA, direction / np.linalg.norm(direction)


def ground_point(px: float, py: float) -> np.ndarray:
    origin, d = pixel_ray(px, py)
    return origin + d * (-origin[2] / d[2])


def to_pixel(point) -> tuple[float, float]:
    return pinhole.to_pixel(point, CAMERA, LOOK_AT, VIEWPORT, FOV)


class Dashboard:
    def __init__(self, tmp_path):
        self.services = Services.create(service_settings(tmp_path))
        self.view = DashboardView(self.services, "test", port=free_port(),
                                  environment_map=False)
        port = free_port()
        config = uvicorn.Config(create_app(services=self.services), host="127.0.0.1",
                                port=port, log_level="warning")
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run, daemon=True)
        self.thread.start()
        self.api = f"http://127.0.0.1:{port}"
        camera = ",".join(f"{c:g}" for c in CAMERA)
        look_at = ",".join(f"{c:g}" for c in LOOK_AT)
        self.viewer = f"{self.view.url}?initialCameraPosition={camera}" \
                      f"&initialCameraLookAt={look_at}"
        deadline = time.time() + 20
        while not self.server.started and time.time() < deadline:
            time.sleep(0.05)

    def close(self):
        self.server.should_exit = True
        self.thread.join(timeout=10)
        self.view.stop()
        self.services.close()


@pytest.fixture
def dashboard(tmp_path):
    board = Dashboard(tmp_path)
    yield board
    board.close()


def open_view(browser, dashboard):
    page = browser.new_page(viewport={"width": VIEWPORT[0], "height": VIEWPORT[1]})
    page.goto(dashboard.viewer)
    page.wait_for_selector("canvas", timeout=60_000)
    page.get_by_text("Connected").wait_for(timeout=60_000)
    page.get_by_text("nodes,").wait_for(timeout=60_000)  # the site panel: the scene is sent
    page.wait_for_timeout(1500)  # let the renderer draw the scene it received
    return page


def poll(fetch, ok, timeout=15.0):
    deadline = time.time() + timeout
    while True:
        value = fetch()
        if ok(value) or time.time() > deadline:
            return value
        time.sleep(0.2)


def test_view_renders_the_twin(browser, dashboard):
    from PIL import Image

    page = open_view(browser, dashboard)
    image = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"), dtype=float)
    page.close()
    canvas = image[:, : VIEWPORT[0] // 2]  # left of the control panel
    colours = {tuple(c) for c in canvas[::8, ::8].reshape(-1, 3).astype(int) // 16}
    assert canvas.std() > 15, "the view is a flat colour"
    assert len(colours) > 20, f"only {len(colours)} colours: nothing drawn"
    # The ground (dark asphalt, 0.3 0.3 0.32) fills the middle of the view.
    centre = image[VIEWPORT[1] // 2 - 5: VIEWPORT[1] // 2 + 5,
                   VIEWPORT[0] // 2 - 5: VIEWPORT[0] // 2 + 5].mean(axis=(0, 1))
    assert centre.max() < 170 and abs(centre[0] - centre[2]) < 30


def test_click_on_the_ground_creates_a_goal(browser, dashboard):
    page = open_view(browser, dashboard)
    page.mouse.click(VIEWPORT[0] / 2, VIEWPORT[1] / 2)
    page.get_by_text("(not started)").wait_for(timeout=10_000)
    assert httpx.get(f"{dashboard.api}/api/missions").json()["count"] == 0
    page.get_by_role("button", name="Start mission").click()
    answer = poll(lambda: httpx.get(f"{dashboard.api}/api/missions").json(),
                  lambda m: m["count"] > 0)
    page.close()
    assert answer["count"] == 1
    goal = answer["data"][0]["goals"][0]
    assert goal["node"] == 2
    assert (goal["requested"]["x"], goal["requested"]["y"]) == pytest.approx(
        (LOOK_AT[0], LOOK_AT[1]), abs=0.3)


def test_authored_node_and_edge_survive_a_reload(browser, dashboard):
    page = open_view(browser, dashboard)
    page.get_by_role("combobox").first.click()  # viser's Mode dropdown (a Mantine select)
    page.get_by_role("option", name="Author graph").click()
    page.get_by_role("button", name="Save").wait_for(timeout=10_000)
    target = ground_point(VIEWPORT[0] / 2 - 120, VIEWPORT[1] / 2 + 50)
    page.mouse.click(VIEWPORT[0] / 2 - 120, VIEWPORT[1] / 2 + 50)
    page.get_by_text("(unsaved changes)").wait_for(timeout=10_000)
    node_2 = to_pixel((10.0, 0.0, NODE_LIFT))
    page.mouse.click(*node_2)  # select node 2 as well
    page.get_by_text("Selected nodes: ").filter(has_text=", 2 ").wait_for(timeout=10_000)
    page.get_by_role("button", name="Connect both ways").click()
    page.get_by_role("button", name="Save").click()
    page.get_by_text("Saved as version").wait_for(timeout=10_000)

    page.reload()
    page.get_by_text("6 nodes, 12 edges").wait_for(timeout=60_000)
    page.close()
    graph = httpx.get(f"{dashboard.api}/api/sites/test/graph").json()
    nodes = {f["properties"]["id"]: f["geometry"]["coordinates"] for f in graph["features"]
             if f["geometry"]["type"] == "Point"}
    new = [n for n in nodes if n not in (1, 2, 3, 4, 5)]
    assert len(new) == 1
    assert nodes[new[0]] == pytest.approx(list(target[:2]), abs=0.3)
    ends = {(f["properties"]["startid"], f["properties"]["endid"]) for f in graph["features"]
            if f["geometry"]["type"] != "Point"}
    assert {(new[0], 2), (2, new[0])} <= ends
