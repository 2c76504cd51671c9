"""The mission state machine (DESIGN.md, "The closed loop")."""

from enum import StrEnum


class MissionState(StrEnum):
    QUEUED = "queued"
    RUNNING = "running"
    PAUSED = "paused"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"
    INTERRUPTED = "interrupted"
    """The service stopped while the mission was running or paused."""


S = MissionState
TRANSITIONS: dict[MissionState, frozenset[MissionState]] = {
    S.QUEUED: frozenset({S.RUNNING, S.CANCELLED}),
    S.RUNNING: frozenset({S.PAUSED, S.SUCCEEDED, S.FAILED, S.CANCELLED, S.INTERRUPTED}),
    S.PAUSED: frozenset({S.RUNNING, S.CANCELLED, S.FAILED, S.INTERRUPTED}),
    S.SUCCEEDED: frozenset(),
    S.FAILED: frozenset(),
    S.CANCELLED: frozenset(),
    S.INTERRUPTED: frozenset({S.QUEUED}),  # may be queued again
}
ACTIVE = frozenset({S.RUNNING, S.PAUSED})
FINAL = frozenset({S.SUCCEEDED, S.FAILED, S.CANCELLED})


def can_transition(current: MissionState, new: MissionState) -> bool:
    return new in TRANSITIONS[current]
