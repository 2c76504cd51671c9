"""The mission store: missions, their events, telemetry and statistics, and graph versions, in
SQLAlchemy.

SQLite file by default (any SQLAlchemy URL works). Telemetry is kept as compact chunks: each
chunk is a float32 array (rows x columns, the first column is time) compressed with zlib, so a
30-minute mission at 50 Hz with twenty channels takes a few megabytes. A mission's statistics
are one row of their own (the headline figures as JSON, the whole as compressed JSON), so that
listing missions never reads heat maps and series. Graph versions keep the whole file text,
compressed, with its SHA-256.
"""

import hashlib
import json
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
from sqlalchemy import (
    JSON,
    DateTime,
    Float,
    ForeignKey,
    Integer,
    LargeBinary,
    String,
    Text,
    UniqueConstraint,
    create_engine,
    event,
    func,
    select,
    update,
)
from sqlalchemy.engine import Engine
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column, sessionmaker

from app.mission_states import ACTIVE, MissionState, can_transition


class Base(DeclarativeBase):
    pass


def _now() -> datetime:
    return datetime.now(UTC)


class MissionRow(Base):
    __tablename__ = "missions"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    site: Mapped[str] = mapped_column(String(64), index=True)
    state: Mapped[str] = mapped_column(String(16), index=True)
    goals: Mapped[list] = mapped_column(JSON)
    plan: Mapped[dict] = mapped_column(JSON, default=dict)
    summary: Mapped[dict] = mapped_column(JSON, default=dict)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=_now)
    updated_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=_now)
    started_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    finished_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))


class EventRow(Base):
    __tablename__ = "events"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    mission_id: Mapped[int] = mapped_column(ForeignKey("missions.id"), index=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=_now)
    t: Mapped[float | None] = mapped_column(Float)
    kind: Mapped[str] = mapped_column(String(32))
    message: Mapped[str] = mapped_column(Text)
    data: Mapped[dict] = mapped_column(JSON, default=dict)


class TelemetryChunkRow(Base):
    __tablename__ = "telemetry_chunks"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    mission_id: Mapped[int] = mapped_column(ForeignKey("missions.id"), index=True)
    seq: Mapped[int] = mapped_column(Integer)
    t0: Mapped[float] = mapped_column(Float)
    t1: Mapped[float] = mapped_column(Float)
    rows: Mapped[int] = mapped_column(Integer)
    columns: Mapped[list] = mapped_column(JSON)
    data: Mapped[bytes] = mapped_column(LargeBinary)
    __table_args__ = (UniqueConstraint("mission_id", "seq"),)


class StatisticsRow(Base):
    __tablename__ = "mission_statistics"
    mission_id: Mapped[int] = mapped_column(ForeignKey("missions.id"), primary_key=True)
    updated_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=_now)
    headline: Mapped[dict] = mapped_column(JSON, default=dict)
    data: Mapped[bytes] = mapped_column(LargeBinary)


class GraphVersionRow(Base):
    __tablename__ = "graph_versions"
    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    site: Mapped[str] = mapped_column(String(64), index=True)
    version: Mapped[int] = mapped_column(Integer)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=_now)
    reason: Mapped[str] = mapped_column(Text)
    sha256: Mapped[str] = mapped_column(String(64))
    size: Mapped[int] = mapped_column(Integer)
    content: Mapped[bytes] = mapped_column(LargeBinary)
    __table_args__ = (UniqueConstraint("site", "version"),)


# --- records handed out (plain data, detached from the session) -------------------------------


@dataclass(frozen=True)
class Mission:
    id: int
    site: str
    state: MissionState
    goals: list
    plan: dict
    summary: dict
    created_at: datetime
    updated_at: datetime
    started_at: datetime | None
    finished_at: datetime | None


@dataclass(frozen=True)
class Event:
    id: int
    mission_id: int
    created_at: datetime
    t: float | None
    kind: str
    message: str
    data: dict


@dataclass(frozen=True)
class GraphVersion:
    site: str
    version: int
    created_at: datetime
    reason: str
    sha256: str
    size: int


class InvalidTransition(ValueError):
    """A state change the mission state machine does not allow."""


def _mission(row: MissionRow) -> Mission:
    return Mission(row.id, row.site, MissionState(row.state), list(row.goals), dict(row.plan),
                   dict(row.summary), _utc(row.created_at), _utc(row.updated_at),
                   _utc(row.started_at), _utc(row.finished_at))


def _utc(value: datetime | None) -> datetime | None:
    """SQLite gives naive datetimes back; they were stored as UTC."""
    if value is not None and value.tzinfo is None:
        return value.replace(tzinfo=UTC)
    return value


def sha256(content: bytes) -> str:
    return hashlib.sha256(content).hexdigest()


class Store:
    """All reads and writes of the mission store; each method is one transaction."""

    def __init__(self, url: str):
        if url.startswith("sqlite:///") and url != "sqlite:///:memory:":
            Path(url.removeprefix("sqlite:///")).parent.mkdir(parents=True, exist_ok=True)
        self.engine: Engine = create_engine(url)
        if self.engine.dialect.name == "sqlite":
            event.listen(self.engine, "connect", _sqlite_pragmas)
        Base.metadata.create_all(self.engine)
        self._session = sessionmaker(self.engine, expire_on_commit=False)

    def close(self) -> None:
        self.engine.dispose()

    # --- missions -------------------------------------------------------------------------------

    def create_mission(self, site: str, goals: list, plan: dict) -> Mission:
        with self._session.begin() as s:
            row = MissionRow(site=site, state=MissionState.QUEUED.value, goals=goals, plan=plan,
                             summary={})
            s.add(row)
            s.flush()
            s.add(EventRow(mission_id=row.id, kind="created",
                           message=f"mission queued with {len(goals)} goal(s)", data={}))
            return _mission(row)

    def get_mission(self, mission_id: int) -> Mission | None:
        with self._session() as s:
            row = s.get(MissionRow, mission_id)
            return _mission(row) if row else None

    def list_missions(self, site: str | None = None, state: MissionState | None = None,
                      limit: int = 50, offset: int = 0) -> tuple[list[Mission], int]:
        query = select(MissionRow)
        if site is not None:
            query = query.where(MissionRow.site == site)
        if state is not None:
            query = query.where(MissionRow.state == state.value)
        with self._session() as s:
            total = s.scalar(select(func.count()).select_from(query.subquery()))
            rows = s.scalars(query.order_by(MissionRow.id.desc()).limit(limit).offset(offset))
            return [_mission(r) for r in rows], int(total or 0)

    def oldest_queued(self) -> Mission | None:
        """The mission that has waited longest for the robot."""
        with self._session() as s:
            row = s.scalars(select(MissionRow).where(
                MissionRow.state == MissionState.QUEUED.value).order_by(MissionRow.id)
                .limit(1)).first()
            return _mission(row) if row is not None else None

    def update_summary(self, mission_id: int, summary: dict) -> None:
        """Replace a mission's summary (progress while it runs, statistics after) whatever
        its state."""
        with self._session.begin() as s:
            row = self._row(s, mission_id)
            row.summary, row.updated_at = summary, _now()

    def update_goals(self, mission_id: int, goals: list, plan: dict) -> Mission:
        """Replace the goals of a mission that has not started yet."""
        with self._session.begin() as s:
            row = self._row(s, mission_id)
            if row.state != MissionState.QUEUED:
                raise InvalidTransition(f"mission {mission_id} is {row.state}: only a queued "
                                        "mission takes more goals")
            row.goals, row.plan, row.updated_at = goals, plan, _now()
            s.add(EventRow(mission_id=row.id, kind="goals",
                           message=f"goals now {len(goals)}", data={}))
            return _mission(row)

    def set_state(self, mission_id: int, state: MissionState, message: str = "",
                  summary: dict | None = None) -> Mission:
        with self._session.begin() as s:
            row = self._row(s, mission_id)
            current = MissionState(row.state)
            if not can_transition(current, state):
                raise InvalidTransition(f"mission {mission_id} is {current.value}; it cannot "
                                        f"become {state.value}")
            now = _now()
            row.state, row.updated_at = state.value, now
            if state == MissionState.RUNNING and row.started_at is None:
                row.started_at = now
            if state not in ACTIVE and state != MissionState.QUEUED:
                row.finished_at = now
            if summary is not None:
                row.summary = summary
            s.add(EventRow(mission_id=row.id, kind="state",
                           message=message or f"{current.value} -> {state.value}",
                           data={"from": current.value, "to": state.value}))
            return _mission(row)

    def interrupt_active(self) -> list[int]:
        """Mark missions left running or paused by a stopped service as interrupted."""
        with self._session.begin() as s:
            ids = list(s.scalars(select(MissionRow.id).where(
                MissionRow.state.in_([m.value for m in ACTIVE]))))
            if ids:
                s.execute(update(MissionRow).where(MissionRow.id.in_(ids)).values(
                    state=MissionState.INTERRUPTED.value, updated_at=_now()))
                s.add_all(EventRow(mission_id=i, kind="state",
                                   message="service restarted: mission interrupted", data={})
                          for i in ids)
            return ids

    # --- events ---------------------------------------------------------------------------------

    def add_event(self, mission_id: int, kind: str, message: str, data: dict | None = None,
                  t: float | None = None) -> Event:
        with self._session.begin() as s:
            self._row(s, mission_id)
            row = EventRow(mission_id=mission_id, kind=kind, message=message, data=data or {},
                           t=t)
            s.add(row)
            s.flush()
            return Event(row.id, mission_id, _utc(row.created_at), t, kind, message, row.data)

    def events(self, mission_id: int, after_id: int = 0, limit: int = 1000) -> list[Event]:
        with self._session() as s:
            rows = s.scalars(select(EventRow).where(
                EventRow.mission_id == mission_id, EventRow.id > after_id)
                .order_by(EventRow.id).limit(limit))
            return [Event(r.id, r.mission_id, _utc(r.created_at), r.t, r.kind, r.message,
                          dict(r.data)) for r in rows]

    # --- telemetry ------------------------------------------------------------------------------

    def append_telemetry(self, mission_id: int, columns: Sequence[str],
                         rows: np.ndarray) -> int:
        """Store one chunk (rows x columns, column 0 is time in s); returns its sequence no."""
        rows = np.ascontiguousarray(rows, dtype=np.float32)
        if rows.ndim != 2 or rows.shape[1] != len(columns) or not len(rows):
            raise ValueError(f"telemetry rows must be (n > 0, {len(columns)}), got {rows.shape}")
        with self._session.begin() as s:
            self._row(s, mission_id)
            last = s.scalars(select(TelemetryChunkRow).where(
                TelemetryChunkRow.mission_id == mission_id)
                .order_by(TelemetryChunkRow.seq.desc()).limit(1)).first()
            if last is not None and list(last.columns) != list(columns):
                raise ValueError(f"telemetry columns changed: {last.columns} -> {columns}")
            seq = 0 if last is None else last.seq + 1
            s.add(TelemetryChunkRow(mission_id=mission_id, seq=seq, t0=float(rows[0, 0]),
                                    t1=float(rows[-1, 0]), rows=len(rows),
                                    columns=list(columns),
                                    data=zlib.compress(rows.tobytes(), 6)))
            return seq

    def telemetry(self, mission_id: int) -> tuple[list[str], np.ndarray]:
        """All telemetry of a mission: column names and a float32 (n, columns) array."""
        with self._session() as s:
            chunks = list(s.scalars(select(TelemetryChunkRow).where(
                TelemetryChunkRow.mission_id == mission_id).order_by(TelemetryChunkRow.seq)))
        if not chunks:
            return [], np.zeros((0, 0), dtype=np.float32)
        columns = list(chunks[0].columns)
        arrays = [np.frombuffer(zlib.decompress(c.data), dtype=np.float32).reshape(
            c.rows, len(columns)) for c in chunks]
        return columns, np.concatenate(arrays)

    # --- statistics -----------------------------------------------------------------------------

    def set_statistics(self, mission_id: int, statistics: dict, headline: dict) -> None:
        """Keep a mission's statistics (replacing any kept before); `headline` is the part
        `statistics_headlines` hands out."""
        data = zlib.compress(json.dumps(statistics, allow_nan=False).encode(), 6)
        for attempt in range(2):  # another writer may insert between our look and our insert
            try:
                with self._session.begin() as s:
                    self._row(s, mission_id)
                    row = s.get(StatisticsRow, mission_id)
                    if row is None:
                        s.add(StatisticsRow(mission_id=mission_id, headline=headline, data=data))
                    else:
                        row.headline, row.data, row.updated_at = headline, data, _now()
                return
            except IntegrityError:
                if attempt:
                    raise

    def statistics(self, mission_id: int) -> dict | None:
        """The statistics kept with a mission, or None."""
        with self._session() as s:
            row = s.get(StatisticsRow, mission_id)
            return json.loads(zlib.decompress(row.data)) if row is not None else None

    def statistics_headlines(self, mission_ids: Sequence[int]) -> dict[int, dict]:
        """The headline figures of those of the missions that have statistics kept."""
        with self._session() as s:
            rows = s.scalars(select(StatisticsRow).where(
                StatisticsRow.mission_id.in_(list(mission_ids))))
            return {r.mission_id: dict(r.headline) for r in rows}

    # --- graph versions -------------------------------------------------------------------------

    def add_graph_version(self, site: str, content: bytes, reason: str,
                          keep: int | None = None) -> GraphVersion:
        """Record a graph file's content; prunes all but the newest `keep` versions."""
        with self._session.begin() as s:
            latest = s.scalar(select(func.max(GraphVersionRow.version)).where(
                GraphVersionRow.site == site)) or 0
            row = GraphVersionRow(site=site, version=latest + 1, reason=reason,
                                  sha256=sha256(content), size=len(content),
                                  content=zlib.compress(content, 6))
            s.add(row)
            s.flush()
            if keep is not None:
                old = select(GraphVersionRow).where(GraphVersionRow.site == site,
                                                    GraphVersionRow.version <= row.version - keep)
                for stale in s.scalars(old):
                    s.delete(stale)
            return _version(row)

    def graph_versions(self, site: str) -> list[GraphVersion]:
        """Newest first."""
        with self._session() as s:
            rows = s.scalars(select(GraphVersionRow).where(GraphVersionRow.site == site)
                             .order_by(GraphVersionRow.version.desc()))
            return [_version(r) for r in rows]

    def graph_version_content(self, site: str, version: int) -> bytes | None:
        with self._session() as s:
            row = s.scalars(select(GraphVersionRow).where(
                GraphVersionRow.site == site, GraphVersionRow.version == version)).first()
            return zlib.decompress(row.content) if row else None

    @staticmethod
    def _row(s: Session, mission_id: int) -> MissionRow:
        row = s.get(MissionRow, mission_id)
        if row is None:
            raise KeyError(f"no mission {mission_id}")
        return row


def _version(row: GraphVersionRow) -> GraphVersion:
    return GraphVersion(row.site, row.version, _utc(row.created_at), row.reason, row.sha256,
                        row.size)


def _sqlite_pragmas(dbapi_connection, _record) -> None:
    cursor = dbapi_connection.cursor()
    cursor.execute("PRAGMA foreign_keys=ON")
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA busy_timeout=5000")
    cursor.close()
