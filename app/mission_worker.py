"""The service's mission worker: runs queued missions one at a time on the robot, in a thread.

The worker takes the oldest queued mission, marks it running, builds its runner (the site's
graph with the operator's closures, the committed LLC, the prescan) and runs it in real time,
with the store's recorder and the live view's publishers in the loop. Pause, resume and cancel
reach the running loop through its `MissionControl`; the store's state changes at once. A
service killed during a mission leaves it running in the store, which the next start marks
interrupted (`Store.interrupt_active`), with its telemetry up to the last flush.
"""

import logging
import threading

import numpy as np

from app.autonomy.mission_runner import (
    MissionControl,
    MissionEvent,
    MissionGoal,
    MissionResult,
    Publisher,
    RunnerConfig,
    TickFrame,
)
from app.autonomy.telemetry import COLUMNS, INDEX
from app.mission_records import record_statistics
from app.mission_setup import DEFAULT_NAVIGATOR, MissionSetup
from app.mission_states import FINAL, MissionState
from app.site_graphs import SiteGraphs
from app.store import Mission, Store

log = logging.getLogger("citynav.worker")
S = MissionState


class StoreRecorder:
    """Telemetry (10 Hz) flushed to the store at least every `flush_s`, events as they come,
    and the mission's progress in its summary."""

    def __init__(self, store: Store, mission_id: int, flush_s: float = 1.0):
        self.store, self.mission_id, self.flush_s = store, mission_id, flush_s
        self.rows: list[np.ndarray] = []
        self.last_flush = 0.0
        self.progress: dict = {}
        self.leg, self.leg_length = -1, 0.0

    def tick(self, frame: TickFrame) -> None:
        self.rows.append(frame.row.copy())
        if frame.progress is not None:
            p = frame.progress
            self.progress = {"current_edge": p.current_edge, "next_node": p.next_node,
                             "distance_remaining_m": round(p.distance_remaining_m, 1),
                             "eta_s": round(p.eta_s, 1), "t": round(frame.t, 1),
                             "navigator": frame.navigator, **self._leg_progress(frame)}
        if frame.t - self.last_flush >= self.flush_s:
            self.flush(frame.t)

    def _leg_progress(self, frame: TickFrame) -> dict:
        """The goal the robot heads for and the share of its leg done (by distance: a leg is as
        long as the most that remained of it, so a re-plan that lengthens it sets it back)."""
        goal = int(frame.row[INDEX["goal_index"]])
        remaining = frame.progress.distance_remaining_m
        if goal != self.leg or remaining > self.leg_length:
            self.leg, self.leg_length = goal, remaining
        done = 1.0 - remaining / self.leg_length if self.leg_length > 0 else 1.0
        return {"goal_index": goal, "leg_fraction": round(min(max(done, 0.0), 1.0), 3)}

    def flush(self, t: float) -> None:
        if self.rows:
            self.store.append_telemetry(self.mission_id, COLUMNS, np.array(self.rows))
            self.rows = []
        self.store.update_summary(self.mission_id, {"progress": self.progress})
        self.last_flush = t

    def event(self, event: MissionEvent) -> None:
        self.store.add_event(self.mission_id, event.kind, event.message, event.data, t=event.t)

    def close(self, result: MissionResult) -> None:
        self.flush(result.sim_s)


class MissionWorker:
    def __init__(self, store: Store, graphs: SiteGraphs, setup: MissionSetup,
                 config: RunnerConfig | None = None, navigator: str = DEFAULT_NAVIGATOR,
                 poll_s: float = 0.5):
        self.store, self.graphs, self.setup = store, graphs, setup
        self.config = config or RunnerConfig(realtime=True)
        self.navigator = navigator
        self.poll_s = poll_s
        self.publishers: list[Publisher] = []
        """Extra publishers for every mission (the live view)."""
        self.current: int | None = None
        self.control: MissionControl | None = None
        self._wake, self._stop = threading.Event(), threading.Event()
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._loop, name="mission-worker", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self, timeout: float = 10.0) -> None:
        """Cancel the running mission and end the thread."""
        self._stop.set()
        with self._lock:
            if self.control is not None:
                self.control.cancel()
        self._wake.set()
        if self._thread.is_alive():
            self._thread.join(timeout)

    def notify(self) -> None:
        """A mission was queued: look now instead of at the next poll."""
        self._wake.set()

    # --- controls (called from the API's threads) ----------------------------------------------

    def pause(self, mission_id: int) -> Mission:
        mission = self.store.set_state(mission_id, S.PAUSED, "paused by the operator")
        self._control(mission_id, MissionControl.pause)
        return mission

    def resume(self, mission_id: int) -> Mission:
        mission = self.store.set_state(mission_id, S.RUNNING, "resumed by the operator")
        self._control(mission_id, MissionControl.resume)
        return mission

    def cancel(self, mission_id: int) -> Mission:
        mission = self.store.set_state(mission_id, S.CANCELLED, "cancelled by the operator")
        self._control(mission_id, MissionControl.cancel)
        return mission

    def _control(self, mission_id: int, action) -> None:
        with self._lock:
            if self.current == mission_id and self.control is not None:
                action(self.control)

    # --- the thread ------------------------------------------------------------------------------

    def _loop(self) -> None:
        while not self._stop.is_set():
            mission = self.store.oldest_queued()
            if mission is None:
                self._wake.wait(self.poll_s)
                self._wake.clear()
                continue
            try:
                self._run(mission)
            except Exception as err:  # a mission that breaks must not stop the worker
                log.exception("mission %d failed to run", mission.id)
                self._finish(mission.id, S.FAILED, f"internal error: {err}", {})

    def _run(self, mission: Mission) -> None:
        sg = self.graphs.get(mission.site)
        goals = [MissionGoal(g["node"], g.get("name")) for g in mission.goals]
        closed = {e: "closed by the operator" for e in sg.router.closed_edges
                  if e not in sg.beyond_llc}
        control = MissionControl()
        recorder = StoreRecorder(self.store, mission.id)
        self.store.set_state(mission.id, S.RUNNING, "the robot takes the mission")
        runner = self.setup.runner(sg.site, sg.graph, goals, self.navigator,
                                   (recorder, *self.publishers), self.config, control, closed)
        with self._lock:
            self.current, self.control = mission.id, control
        try:
            result = runner.run()
        finally:
            with self._lock:
                self.current, self.control = None, None
        state = {"succeeded": S.SUCCEEDED, "cancelled": S.CANCELLED}.get(result.state, S.FAILED)
        if self._stop.is_set() and result.state == "cancelled":
            return  # the service stops: the next start marks the mission interrupted
        self._finish(mission.id, state, result.reason, result.summary())

    def _finish(self, mission_id: int, state: MissionState, reason: str, summary: dict) -> None:
        current = self.store.get_mission(mission_id)
        if current is None:
            return
        if current.state in FINAL:  # cancelled through the API meanwhile: keep the summary
            self.store.update_summary(mission_id, summary)
        else:
            if current.state == S.PAUSED and state != S.CANCELLED:
                self.store.set_state(mission_id, S.RUNNING, "resumed to finish")
            self.store.set_state(mission_id, state, reason, summary)
        try:  # the statistics as the paper computes them, kept with the mission
            record_statistics(self.store, mission_id)
        except Exception:
            log.exception("mission %d: statistics not kept (computed on request)", mission_id)
