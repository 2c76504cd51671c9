"""What is kept of a mission beside its state: its statistics and its recording as MCAP.

The statistics are computed from the telemetry and events in the store (`record_statistics`,
which the worker calls when a mission ends) and kept with the mission; `statistics_of` hands
them out, computing them from the stored telemetry where none are kept (a mission still
running, or one a stopped service interrupted). `MemoryRecorder` is the same recording for a
mission run without a store (`citynav mission --mcap`).
"""

import logging
from dataclasses import dataclass
from typing import BinaryIO

import numpy as np

from app.autonomy.mission_runner import MissionEvent, MissionResult, TickFrame
from app.autonomy.mission_statistics import headline, mission_statistics, robot_mass
from app.autonomy.telemetry import COLUMNS
from app.mcap_export import write_mcap
from app.mission_states import FINAL
from app.store import Mission, Store

log = logging.getLogger("citynav.records")
MAX_EVENTS = 100_000


@dataclass(frozen=True)
class Statistics:
    data: dict
    stored: bool
    """kept with the mission (False: computed now from the telemetry stored so far)."""


def compute_statistics(store: Store, mission_id: int) -> dict:
    """A mission's statistics from its stored telemetry and events."""
    columns, rows = store.telemetry(mission_id)
    events = store.events(mission_id, limit=MAX_EVENTS)
    return mission_statistics(rows, robot_mass(), columns or COLUMNS, events)


def record_statistics(store: Store, mission_id: int) -> dict:
    """Compute a mission's statistics and keep them with it."""
    statistics = compute_statistics(store, mission_id)
    store.set_statistics(mission_id, statistics, headline(statistics))
    return statistics


def statistics_of(store: Store, mission: Mission) -> Statistics:
    """The statistics kept with a mission; else computed from its telemetry (and kept, once the
    mission has ended: a mission of a service stopped before it could keep them)."""
    kept = store.statistics(mission.id)
    if kept is not None:
        return Statistics(kept, True)
    if mission.state in FINAL:
        return Statistics(record_statistics(store, mission.id), True)
    return Statistics(compute_statistics(store, mission.id), False)


def mission_mcap(store: Store, mission: Mission, out: BinaryIO) -> None:
    """A stored mission's recording as MCAP (see app.mcap_export)."""
    columns, rows = store.telemetry(mission.id)
    statistics = statistics_of(store, mission).data
    start_ns = int(mission.started_at.timestamp() * 1e9) if mission.started_at else 0
    write_mcap(out, columns or list(COLUMNS), rows, _timed_events(store, mission), statistics,
               start_ns,
               {"mission": str(mission.id), "site": mission.site, "state": mission.state.value,
                "goals": ", ".join(g.get("name") or f"node {g['node']}" for g in mission.goals)})


@dataclass(frozen=True)
class TimedEvent:
    t: float | None
    kind: str
    message: str


def _timed_events(store: Store, mission: Mission) -> list[TimedEvent]:
    """The mission's events, those the store made (state changes) timed by the wall clock from
    the mission's start (mission time, as long as the mission runs in real time)."""
    out = []
    for e in store.events(mission.id, limit=MAX_EVENTS):
        t = e.t
        if t is None and mission.started_at is not None:
            t = max(0.0, (e.created_at - mission.started_at).total_seconds())
        out.append(TimedEvent(t, e.kind, e.message))
    return out


class MemoryRecorder:
    """A publisher that keeps a mission's telemetry and events in memory."""

    def __init__(self):
        self.rows: list[np.ndarray] = []
        self.events: list[MissionEvent] = []
        self.result: MissionResult | None = None

    def tick(self, frame: TickFrame) -> None:
        self.rows.append(frame.row.copy())

    def event(self, event: MissionEvent) -> None:
        self.events.append(event)

    def close(self, result: MissionResult) -> None:
        self.result = result

    def array(self) -> np.ndarray:
        return np.array(self.rows).reshape(-1, len(COLUMNS))

    def statistics(self) -> dict:
        return mission_statistics(self.array(), robot_mass(), COLUMNS, self.events)

    def write_mcap(self, out: BinaryIO, metadata: dict[str, str], start_ns: int = 0) -> dict:
        """The recording as MCAP; returns the statistics written with it."""
        statistics = self.statistics()
        write_mcap(out, list(COLUMNS), self.array(), self.events, statistics, start_ns, metadata)
        return statistics
