"""The live view's publisher: the mission loop hands it every tick, a thread of its own draws.

`LivePublisher` is a `Publisher` of the mission runner. `tick` only copies what the view needs
of the frame into one slot (the latest sample: a few small arrays and references to snapshots
the runner never changes again) and appends the speeds to a one-minute history; it takes no
lock that drawing holds, so a slow browser or a slow scene never slows the loop. A thread
takes the slot at `rate_hz` (10 Hz) and hands it to the sink (the view's scene and panels);
events and the mission's end are handed over the same way, in order.
"""

import logging
import math
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Protocol

import mujoco
import numpy as np

from app.autonomy.anchor_pursuit import RouteProgress, Waypoints
from app.autonomy.elevation_map import ElevationMap
from app.autonomy.mission_runner import MissionEvent, MissionResult, TickFrame, sensor_mount
from app.autonomy.people_buffer import PeopleBuffer
from app.autonomy.telemetry import INDEX
from sim.sensors import FRONT_DOME, REAR_DOME, VLP16

log = logging.getLogger("citynav.view")
HISTORY_S = 60.0
LIDARS = (VLP16, FRONT_DOME, REAR_DOME)


@dataclass(frozen=True)
class LiveSample:
    """What the view draws of one tick (its own copies, or snapshots nobody changes)."""

    t: float
    row: np.ndarray
    """the tick's telemetry row (app/autonomy/telemetry.py COLUMNS)."""
    estimate: np.ndarray
    """4x4 estimated base pose."""
    body_pos: np.ndarray
    """(n, 3) ground-truth positions of the view's bodies, in `LivePublisher.body_names` order
    (NaN where the mission's world has no such body)."""
    body_quat: np.ndarray
    elevation: ElevationMap
    people: PeopleBuffer
    route: np.ndarray
    waypoints: Waypoints | None
    progress: RouteProgress | None
    command: np.ndarray
    path: np.ndarray
    navigator: str
    state: str
    scans: dict
    """sensor name -> LidarScan (points in the sensor frame)."""
    mounts: dict
    """sensor name -> 4x4 mounting pose in the base frame."""


@dataclass(frozen=True)
class History:
    """The last minute of ticks: time, true speed, commanded speed, COT_mech (NaN below
    0.2 m/s, where the paper leaves it out)."""

    t: np.ndarray
    speed: np.ndarray
    command: np.ndarray
    cot: np.ndarray


class LiveSink(Protocol):
    """What the publisher's thread draws into (the view)."""

    def show(self, sample: LiveSample, history: History) -> None: ...

    def announce(self, item: MissionEvent | MissionResult) -> None: ...

    def idle(self) -> None: ...


class LivePublisher:
    """Publisher of the mission runner for the live view (see the module docstring)."""

    def __init__(self, sink: LiveSink, body_names: list[str], rate_hz: float = 10.0,
                 history_s: float = HISTORY_S):
        self.sink, self.body_names = sink, list(body_names)
        self.period = 1.0 / rate_hz
        self._lock = threading.Lock()  # held for a swap or an append, never while drawing
        self._sample: LiveSample | None = None
        self._announcements: list[MissionEvent | MissionResult] = []
        self._history: deque[tuple[float, float, float, float]] = deque(
            maxlen=int(round(history_s * 10)) + 1)  # the loop ticks at 10 Hz
        self._model: mujoco.MjModel | None = None
        self._ids = np.zeros(0, dtype=int)
        self._mounts: dict[str, np.ndarray] = {}
        self._mass = 1.0
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.pushes = 0
        """samples drawn so far (tests, benchmarks)."""

    # --- the loop's side (the Publisher protocol) ----------------------------------------------

    def tick(self, frame: TickFrame) -> None:
        world = frame.world
        if world.model is not self._model:
            self._bind(world)
        data, ok = world.data, self._ids >= 0
        pos = np.full((len(self._ids), 3), np.nan)
        quat = np.full((len(self._ids), 4), np.nan)
        pos[ok], quat[ok] = data.xpos[self._ids[ok]], data.xquat[self._ids[ok]]
        row = frame.row.copy()
        sample = LiveSample(
            frame.t, row, frame.estimate.copy(), pos, quat, frame.elevation, frame.people,
            np.array(frame.route, dtype=float), frame.waypoints, frame.progress,
            np.array(frame.output.command, dtype=float), np.array(frame.output.path),
            frame.navigator, frame.state, dict(frame.scans), self._mounts)
        speed = math.hypot(row[INDEX["true_vx"]], row[INDEX["true_vy"]])
        commanded = math.hypot(row[INDEX["cmd_vx"]], row[INDEX["cmd_vy"]])
        cot = row[INDEX["power_w"]] / (self._mass * 9.81 * speed) if speed > 0.2 else math.nan
        with self._lock:
            if self._history and frame.t < self._history[-1][0]:
                self._history.clear()  # another mission
            self._history.append((frame.t, speed, commanded, cot))
            self._sample = sample

    def event(self, event: MissionEvent) -> None:
        with self._lock:
            if event.kind == "start":
                self._history.clear()
            self._announcements.append(event)

    def close(self, result: MissionResult) -> None:
        with self._lock:
            self._announcements.append(result)

    def _bind(self, world) -> None:
        """Body ids and sensor mounts of a mission's world (once per mission)."""
        model = world.model
        self._ids = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
                              for name in self.body_names], dtype=int)
        self._mounts = {s.name: sensor_mount(model, s.site) for s in LIDARS
                        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, s.site) >= 0}
        self._mass = float(world.index.mass)
        self._model = model

    # --- the drawing thread ----------------------------------------------------------------------

    def start(self) -> None:
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="live-view", daemon=True)
            self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)

    def _run(self) -> None:
        due = time.monotonic()
        while True:
            due += self.period  # a fixed cadence, whatever a push takes
            if self._stop.wait(max(0.0, due - time.monotonic())):
                return
            try:
                self.push()
            except Exception:  # the view must never stop following missions
                log.exception("live view: drawing failed")
            due = max(due, time.monotonic() - self.period)  # behind: no burst to catch up

    def push(self) -> bool:
        """Draw the latest sample (if a new one came), then the announcements; True if a
        sample was drawn."""
        with self._lock:
            sample, self._sample = self._sample, None
            announcements, self._announcements = self._announcements, []
            rows = np.array(self._history, dtype=float).reshape(-1, 4) if sample else None
        if sample is not None:
            history = History(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3])
            self.sink.show(sample, history)
            self.pushes += 1
        for item in announcements:
            self.sink.announce(item)
        self.sink.idle()
        return sample is not None
