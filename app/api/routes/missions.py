"""Missions: an ordered list of goals, stored as queued until the runner executes them."""

import io
import math
from typing import Annotated

from fastapi import APIRouter, HTTPException, Query, Response, status

from app.api.responses import GOALS, INVALID, NO_MISSION, answer
from app.deps import GraphsDep, MissionId, MissionsDep, StoreDep
from app.mission_records import mission_mcap, statistics_of
from app.mission_states import ACTIVE, MissionState
from app.schemas import (
    SITE_NAME,
    EventOut,
    GoalsAdd,
    MissionCreate,
    MissionOut,
    MissionsOut,
    TelemetryOut,
)
from app.statistics_schemas import MissionStatisticsOut

router = APIRouter(prefix="/missions", tags=["missions"])


@router.post("", response_model=MissionOut, status_code=status.HTTP_201_CREATED,
             responses=GOALS)
def create_mission(missions: MissionsDep, graphs: GraphsDep, body: MissionCreate) -> MissionOut:
    """Goals are node ids, goal names, map points or lat/lon; each becomes a node (points snap
    to the nearest) and the route is planned."""
    if body.site not in graphs.site_names():
        raise HTTPException(404, f"no site {body.site!r}")
    goals = [g.model_dump() for g in body.goals]
    return MissionOut.of(missions.create(body.site, goals))


@router.get("", response_model=MissionsOut, responses=INVALID)
def list_missions(store: StoreDep,
                  site: Annotated[str | None, Query(pattern=SITE_NAME)] = None,
                  state: MissionState | None = None,
                  limit: Annotated[int, Query(ge=1, le=500)] = 50,
                  offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> MissionsOut:
    """Newest first."""
    found, count = store.list_missions(site, state, limit, offset)
    return MissionsOut(data=[MissionOut.of(m) for m in found], count=count)


@router.get("/{mission_id}", response_model=MissionOut, responses=NO_MISSION | INVALID)
def get_mission(missions: MissionsDep, mission_id: MissionId) -> MissionOut:
    return MissionOut.of(missions.get(mission_id))


@router.post("/{mission_id}/goals", response_model=MissionOut, responses=GOALS | answer(
    404, "No such mission, or a goal names a node or goal the site's graph does not have."))
def add_goals(missions: MissionsDep, mission_id: MissionId, body: GoalsAdd) -> MissionOut:
    """Append goals to a queued mission."""
    return MissionOut.of(missions.add_goals(mission_id, [g.model_dump() for g in body.goals]))


@router.post("/{mission_id}/cancel", response_model=MissionOut, responses=NO_MISSION | answer(
    409, "The mission has finished already.") | INVALID)
def cancel_mission(missions: MissionsDep, mission_id: MissionId) -> MissionOut:
    return MissionOut.of(missions.cancel(mission_id))


@router.post("/{mission_id}/pause", response_model=MissionOut, responses=NO_MISSION | answer(
    409, "The mission is not running.") | INVALID)
def pause_mission(missions: MissionsDep, mission_id: MissionId) -> MissionOut:
    """Stop the robot where it stands; the mission waits for `resume`."""
    return MissionOut.of(missions.pause(mission_id))


@router.post("/{mission_id}/resume", response_model=MissionOut, responses=NO_MISSION | answer(
    409, "The mission is not paused.") | INVALID)
def resume_mission(missions: MissionsDep, mission_id: MissionId) -> MissionOut:
    return MissionOut.of(missions.resume(mission_id))


@router.get("/{mission_id}/events", response_model=list[EventOut],
            responses=NO_MISSION | INVALID)
def mission_events(missions: MissionsDep, store: StoreDep, mission_id: MissionId,
                   after: Annotated[int, Query(ge=0, le=2**62)] = 0,
                   limit: Annotated[int, Query(ge=1, le=5000)] = 1000) -> list[EventOut]:
    """Events in order; `after` gives only those after an event id (for polling)."""
    missions.get(mission_id)
    return [EventOut.of(e) for e in store.events(mission_id, after, limit)]


@router.get("/{mission_id}/telemetry", response_model=TelemetryOut,
            responses=NO_MISSION | INVALID)
def mission_telemetry(missions: MissionsDep, store: StoreDep, mission_id: MissionId,
                      max_rows: Annotated[int, Query(ge=1, le=100_000)] = 5000) -> TelemetryOut:
    """Recorded telemetry (time first), thinned evenly to at most `max_rows` rows."""
    missions.get(mission_id)
    columns, rows = store.telemetry(mission_id)
    step = max(1, -(-len(rows) // max_rows))
    thinned = [[v if math.isfinite(v) else None for v in row] for row in rows[::step].tolist()]
    return TelemetryOut(columns=columns, rows=thinned, count=len(rows))


@router.get("/{mission_id}/statistics", response_model=MissionStatisticsOut,
            responses=NO_MISSION | INVALID)
def mission_statistics(missions: MissionsDep, store: StoreDep,
                       mission_id: MissionId) -> MissionStatisticsOut:
    """Statistics as the paper computes them: speed, COT, tracking error, sum of tau^2, heat
    map, gait, localization error, events. Those kept when the mission ended, else computed
    from the telemetry stored so far (`partial` while it runs)."""
    mission = missions.get(mission_id)
    found = statistics_of(store, mission)
    return MissionStatisticsOut(mission_id=mission.id, state=mission.state, stored=found.stored,
                                partial=mission.state in ACTIVE | {MissionState.QUEUED},
                                **found.data)


MCAP_ANSWER = {200: {"description": "The recording as an MCAP file (Foxglove schemas, JSON "
                                    "messages).",
                     "content": {"application/octet-stream": {
                         "schema": {"type": "string", "format": "binary"}}}}}


@router.get("/{mission_id}/mcap", response_class=Response,
            responses=MCAP_ANSWER | NO_MISSION | INVALID)
def mission_mcap_file(missions: MissionsDep, store: StoreDep, mission_id: MissionId) -> Response:
    """The recorded telemetry (poses, commands, joint states, robot state), events and
    statistics as MCAP, to replay in Foxglove; no LiDAR scans (they are not recorded)."""
    mission = missions.get(mission_id)
    out = io.BytesIO()
    mission_mcap(store, mission, out)
    return Response(out.getvalue(), media_type="application/octet-stream", headers={
        "Content-Disposition": f'attachment; filename="mission-{mission.id}.mcap"'})
