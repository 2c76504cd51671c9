"""The live view's publisher and layers on a made-up tick (no mission runs): tick copies what it
keeps and never waits for drawing; a push puts the sample on the scene's handles; events and
the mission's end become notifications."""

import threading
import time

import mujoco
import numpy as np
import pytest

from app.autonomy.anchor_pursuit import RouteProgress, Waypoints
from app.autonomy.elevation_map import ElevationMap
from app.autonomy.mission_runner import MissionEvent, MissionResult, TickFrame
from app.autonomy.navigator import NavigatorOutput
from app.autonomy.people_buffer import PeopleBuffer
from app.autonomy.telemetry import COLUMNS, INDEX
from app.services import Services
from frontend.live import LivePublisher
from frontend.view import DashboardView
from sim.sensors import VLP16, LidarScan
from sim.world import World
from tests.navsite import free_port, service_settings


@pytest.fixture
def services(tmp_path):
    services = Services.create(service_settings(tmp_path))
    yield services
    services.close()


@pytest.fixture
def view(services):
    view = DashboardView(services, "test", port=free_port(), environment_map=False)
    view.publisher.stop()  # the tests push by hand
    yield view
    view.stop()


@pytest.fixture
def world(services):
    world = World(services.graphs.site("test"), lidars=())
    yield world
    world.close()


def make_frame(world: World, t: float = 1.0, xy=(3.0, 4.0)) -> TickFrame:
    """A tick of a robot at `xy` driving along +x at 1 m/s, a person ahead, a mapped patch."""
    a = world.index.base_qpos_adr
    world.data.qpos[a:a + 3] = (*xy, 0.6)
    world.data.qpos[a + 3:a + 7] = (1.0, 0.0, 0.0, 0.0)
    mujoco.mj_kinematics(world.model, world.data)
    row = np.full(len(COLUMNS), np.nan)
    for name, value in {"t": t, "true_vx": 1.0, "true_vy": 0.0, "cmd_vx": 1.2, "cmd_vy": 0.0,
                        "power_w": 150.0, "loc_status": 0.0, "goal_index": 0.0}.items():
        row[INDEX[name]] = value
    estimate = np.eye(4)
    estimate[:3, 3] = (xy[0] + 0.05, xy[1], 0.6)
    elevation = ElevationMap()
    elevation.move_to(*xy)
    elevation.height[60:100, 60:100] = 0.1
    people = PeopleBuffer()
    people.update(np.array([[xy[0] + 2.0, xy[1]]]), t)
    scan = LidarScan(VLP16.name, t, np.array([[5.0, 0.0, 0.0], [0.0, 5.0, -0.5]]),
                     np.zeros(2), np.zeros(2, dtype=int), np.zeros(2, dtype=int))
    return TickFrame(
        t, row, estimate, world, elevation.snapshot(), people.snapshot(),
        np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]),
        Waypoints((xy[0] + 1.0, xy[1]), (xy[0] + 3.0, xy[1]), False),
        RouteProgress(101, 2, 1, 12.5, 9.0, False),
        NavigatorOutput(np.array([1.2, 0.0, 0.1]), path=np.array([[3.0, 4.0], [5.0, 4.0]])),
        "planner", "running", {VLP16.name: scan})


def test_tick_keeps_copies_not_the_loops_arrays(view, world):
    frame = make_frame(world)
    publisher = view.publisher
    publisher.tick(frame)
    frame.row[:] = -1.0
    frame.estimate[:] = 0.0
    world.data.xpos[:] = 0.0
    frame.output.command[:] = 0.0
    sample = publisher._sample
    assert sample.row[INDEX["t"]] == 1.0 and sample.estimate[0, 3] == pytest.approx(3.05)
    base = publisher.body_names.index("base")
    assert sample.body_pos[base] == pytest.approx([3.0, 4.0, 0.6])
    assert sample.command == pytest.approx([1.2, 0.0, 0.1])
    assert VLP16.name in sample.mounts


class StuckSink:
    """Drawing that hangs until released (a slow browser, a scene in trouble)."""

    def __init__(self):
        self.entered, self.release = threading.Event(), threading.Event()
        self.shown = 0

    def show(self, sample, history):
        self.shown += 1
        self.entered.set()
        self.release.wait(10)

    def announce(self, item):
        pass

    def idle(self):
        pass


def test_tick_never_waits_for_drawing(world):
    sink = StuckSink()
    publisher = LivePublisher(sink, ["base"], rate_hz=50.0)
    publisher.start()
    try:
        frame = make_frame(world)
        publisher.tick(frame)
        assert sink.entered.wait(5), "the drawing thread did not take the sample"
        durations = []
        for k in range(200):  # while drawing hangs
            frame.t = 1.0 + 0.1 * (k + 1)
            tic = time.perf_counter()
            publisher.tick(frame)
            publisher.event(MissionEvent(frame.t, "route", "re-planned"))
            durations.append(time.perf_counter() - tic)
        assert max(durations) < 0.02, f"tick took {max(durations) * 1e3:.1f} ms"
        assert np.median(durations) < 1e-3
        assert publisher._sample.t == pytest.approx(21.0)  # the latest one waits in the slot
    finally:
        sink.release.set()
        publisher.stop()
    assert sink.shown >= 1


def test_push_updates_the_scene_handles(view, world):
    publisher = view.publisher
    view.live.show_lidar.value = True
    publisher.tick(make_frame(world, t=1.0, xy=(3.0, 4.0)))
    assert publisher.push()
    assert not publisher.push()  # nothing new: nothing drawn again
    publisher.tick(make_frame(world, t=1.1, xy=(3.5, 4.0)))
    publisher.push()
    live = view.live
    base = next(f for f in view.scene.bodies.values() if f.name == "/robot/base")
    assert base.position == pytest.approx([3.5, 4.0, 0.6])
    assert live.estimate.visible and live.estimate.position == pytest.approx([3.55, 4.0, 0.6])
    elevation = np.asarray(live.elevation.points)
    assert live.elevation.visible and 50 <= len(elevation) <= 150  # 40 x 40 cells, every 4th
    assert elevation[:, 2] == pytest.approx(0.1, abs=1e-3)
    assert elevation[:, :2].mean(axis=0) == pytest.approx([3.5, 4.0], abs=0.15)  # the patch
    assert len(live.elevation.colors) == len(elevation)
    assert live.people.visible and np.asarray(live.people.points)[0, :2] == pytest.approx(
        [5.5, 4.0])
    assert live.lidar.visible and len(live.lidar.points) == 2
    assert np.asarray(live.lidar.points)[0] == pytest.approx([8.55, 4.0, 0.6], abs=0.5)
    arrow = np.asarray(live.command.points)[0]
    assert live.command.visible and arrow[1] - arrow[0] == pytest.approx([1.2, 0.0, 0.0],
                                                                       abs=1e-5)
    assert live.wp[0].position[:2] == pytest.approx([4.5, 4.0])
    assert live.wp[1].position[:2] == pytest.approx([6.5, 4.0])
    assert live.route.visible and len(live.route.points) == 2
    assert live.path.visible
    assert "planner" in live.status.content
    assert "12.5 m" in live.progress.content and "edge 101" in live.progress.content
    t, speed, command = live.speed_plot.data
    assert len(t) == 2 and speed == pytest.approx([1.0, 1.0]) and command[-1] == 1.2
    cot = live.cot_plot.data[1]
    assert cot[-1] == pytest.approx(150.0 / (world.index.mass * 9.81 * 1.0))
    slow = make_frame(world, t=1.2, xy=(3.5, 4.0))
    slow.row[INDEX["true_vx"]] = 0.1  # below 0.2 m/s: COT held at the last moving value
    publisher.tick(slow)
    live._plotted = -np.inf
    publisher.push()
    assert live.cot_plot.data[1] == pytest.approx([cot[-1]] * 3)
    view.live.show_lidar.value = False
    publisher.close(MissionResult("succeeded", "all 1 goals reached", 1, 1, 0, 0, 0, "planner",
                                  1.1, 1.0, {}, {}, {}))
    publisher.push()
    assert not live.command.visible and not live.route.visible
    assert "succeeded: all 1 goals reached" in live.status.content


def test_events_become_notifications(view, world, monkeypatch):
    told = []
    monkeypatch.setattr(view, "_notify", lambda title, body, colour, who=None,
                        auto_close_seconds=6.0: told.append((title, body, colour,
                                                             auto_close_seconds)))
    publisher = view.publisher
    publisher.event(MissionEvent(0.0, "start", "mission of 2 goals"))
    publisher.event(MissionEvent(4.0, "route", "first route"))  # not told
    publisher.event(MissionEvent(5.0, "replan", "way blocked (stalled)"))
    publisher.event(MissionEvent(6.0, "localization_degenerate", "localization DEGENERATE"))
    publisher.event(MissionEvent(9.0, "goal_reached", "reached node 2"))
    publisher.close(MissionResult("failed", "the robot fell at t = 9.5 s", 1, 2, 0, 1, 1,
                                  "planner", 9.5, 10.0, {}, {}, {}))
    publisher.push()
    titles = [t[0] for t in told]
    assert titles == ["Mission started", "Re-plan", "Localization degraded", "Goal reached",
                      "Mission failed"]
    assert told[-1][1:] == ("the robot fell at t = 9.5 s", "red", None)  # stays until closed


def test_history_is_the_last_minute_of_this_mission(world):
    publisher = LivePublisher(StuckSink(), ["base"], history_s=2.0)
    frame = make_frame(world)
    for k in range(50):
        frame.t = 0.1 * k
        publisher.tick(frame)
    assert len(publisher._history) == 21  # 2 s at 10 Hz
    publisher.event(MissionEvent(0.0, "start", "another mission"))
    frame.t = 0.1
    publisher.tick(frame)
    assert len(publisher._history) == 1
