"""`citynav bench live-view`: the mission loop's real-time factor while browsers watch it live.

One mission to the Hill park (145 m) on the default site, the planner navigator, every sensor,
the localizer and the eight pedestrians on, run as fast as the machine allows (the view's
pace is not the loop's), once per configuration: without the live view, then with the view's
`LivePublisher` in the loop and 0, then 5, headless chromium pages on the view (software WebGL,
as the browser tests launch it). The real-time factor is simulated over wall-clock seconds
from `warmup_s` of mission time on (localization started, the robot driving) for `seconds` of
mission time; the same seed gives every configuration the same mission. Also reported: the
view's drawing rate (samples drawn per wall second) and the loop's time in `tick` per tick.
"""

import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from app.autonomy.mission_runner import MissionControl, MissionGoal, RunnerConfig, TickFrame
from app.mission_setup import MissionSetup
from app.services import Services, llc_capabilities
from app.settings import Settings

GOAL = {"name": "Hill park"}


class Stopwatch:
    """A publisher that times the loop between two mission times (and counts what `drawn`
    counts meanwhile), then cancels the mission."""

    def __init__(self, control: MissionControl, warmup_s: float, seconds: float,
                 drawn=lambda: 0):
        self.control, self.warmup_s, self.seconds, self.drawn = control, warmup_s, seconds, drawn
        self.start: tuple[float, float, int] | None = None
        self.end: tuple[float, float, int] | None = None

    def tick(self, frame: TickFrame) -> None:
        now = time.perf_counter()
        if self.start is None and frame.t >= self.warmup_s:
            self.start = (frame.t, now, self.drawn())
        elif self.start is not None and self.end is None and \
                frame.t - self.start[0] >= self.seconds:
            self.end = (frame.t, now, self.drawn())
            self.control.cancel()

    def event(self, event) -> None:
        pass

    def close(self, result) -> None:
        pass

    def figures(self) -> dict:
        if self.start is None or self.end is None:
            raise RuntimeError("the mission ended before the measurement did")
        sim, wall = self.end[0] - self.start[0], self.end[1] - self.start[1]
        return {"realtime_factor": round(sim / wall, 3), "sim_s": round(sim, 1),
                "wall_s": round(wall, 1),
                "view_samples_per_s": round((self.end[2] - self.start[2]) / wall, 1)}


class TimedTick:
    """The live publisher with the loop's time in its `tick` counted."""

    def __init__(self, publisher):
        self.publisher, self.seconds, self.ticks = publisher, 0.0, 0

    def tick(self, frame: TickFrame) -> None:
        tic = time.perf_counter()
        self.publisher.tick(frame)
        self.seconds += time.perf_counter() - tic
        self.ticks += 1

    def event(self, event) -> None:
        self.publisher.event(event)

    def close(self, result) -> None:
        self.publisher.close(result)


def run_live_view_bench(maps: Path | None = None, viewers: tuple[int, ...] = (0, 5),
                        seconds: float = 30.0, warmup_s: float = 5.0, baseline: bool = True,
                        clients: int = 0) -> dict:
    from frontend.view import DashboardView

    given = {"maps": maps} if maps else {}
    with tempfile.TemporaryDirectory() as data:
        settings = Settings(data_dir=Path(data), run_missions=False, _env_file=None, **given)
        services = Services.create(settings)
        view = DashboardView(services, "default", port=_free_port(), environment_map=False)
        setup = MissionSetup(llc_capabilities(settings))
        goals, _ = services.missions.preview("default", [GOAL])
        goals = [MissionGoal(g["node"], g.get("name")) for g in goals]
        runs = [(None, False, 0)] if baseline else []
        runs += [(n, True, 0) for n in viewers]
        runs += [(0, True, clients)] if clients else []
        try:
            out = [_measure(services, view, setup, goals, n, live, seconds, warmup_s, c)
                   for n, live, c in runs]
        finally:
            view.stop()
            services.close()
    return {"mission": f"default site, spawn -> {GOAL['name']}, planner, as fast as possible",
            "seconds": seconds, "runs": out}


def _measure(services, view, setup, goals, viewers: int | None, live: bool, seconds: float,
             warmup_s: float, clients: int = 0) -> dict:
    sg = services.graphs.get("default")
    control = MissionControl()
    watch = Stopwatch(control, warmup_s, seconds, lambda: view.publisher.pushes)
    timed = TimedTick(view.publisher)
    with _browsers(view.url, viewers or 0), _clients(view.server.get_port(), clients):
        runner = setup.runner(sg.site, sg.graph, goals, "planner",
                              (timed, watch) if live else (watch,),
                              RunnerConfig(realtime=False), control)
        runner.run()
    figures = watch.figures()
    if not live:
        figures["view_samples_per_s"] = None
    return {"live_view": live, "viewers": viewers if live else None,
            "websocket_clients": clients if live else None, **figures,
            "tick_us_mean": round(timed.seconds / timed.ticks * 1e6, 1) if live else None}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _browsers:
    """`n` headless chromium pages on the view, connected and sent the scene, until exit."""

    def __init__(self, url: str, n: int):
        self.url, self.n = url, n
        self._playwright = self._browser = None

    def __enter__(self):
        if not self.n:
            return self
        from playwright.sync_api import sync_playwright

        executable = shutil.which("chromium")
        if executable is None:
            raise RuntimeError("chromium is not installed (apt-get install chromium)")
        self._playwright = sync_playwright().start()
        self._browser = self._playwright.chromium.launch(
            executable_path=executable, headless=True,
            args=["--no-sandbox", "--disable-gpu", "--disable-background-networking"])
        pages = [self._browser.new_page(viewport={"width": 960, "height": 600})
                 for _ in range(self.n)]
        for page in pages:  # all loading at once: each draws while the next one loads
            page.goto(self.url, wait_until="commit")
        for page in pages:
            page.get_by_text("nodes,").wait_for(timeout=600_000)
        return self

    def __exit__(self, *exc):
        if self._browser is not None:
            self._browser.close()
            self._playwright.stop()


CLIENT_SCRIPT = """
import sys, threading
import msgspec, viser, websockets.sync.client as ws
from viser._messages import ViewerCameraMessage
camera = ViewerCameraMessage((1.0, 0.0, 0.0, 0.0), (-15.0, -20.0, 20.0), 1.3, 0.01, 1000.0,
                             600, 960, (-15.0, 0.0, 0.0), (0.0, 0.0, 1.0))
def drain(url):
    with ws.connect(url, subprotocols=[f"viser-v{viser.__version__}"], max_size=None) as c:
        c.send(msgspec.msgpack.encode(camera.as_serializable_dict()))  # now a client
        for _ in c:
            pass
threads = [threading.Thread(target=drain, args=(sys.argv[1],), daemon=True)
           for _ in range(int(sys.argv[2]))]
for t in threads:
    t.start()
sys.stdin.read()
"""


class _clients:
    """`n` websocket clients of the view in another process, speaking viser's protocol (a
    camera message makes each a client) and reading everything it sends: viewers without a
    renderer, until exit."""

    def __init__(self, port: int, n: int):
        self.port, self.n, self._process = port, n, None

    def __enter__(self):
        if self.n:
            self._process = subprocess.Popen(
                [sys.executable, "-c", CLIENT_SCRIPT, f"ws://127.0.0.1:{self.port}",
                 str(self.n)], stdin=subprocess.PIPE)
            time.sleep(3.0)  # connected and sent the scene
        return self

    def __exit__(self, *exc):
        if self._process is not None:
            self._process.stdin.close()
            self._process.terminate()
            self._process.wait(10)
