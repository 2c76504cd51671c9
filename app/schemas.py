"""API input and output schemas (kept apart from the store's rows and the graph's features)."""

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from app.autonomy.graph import MAX_COORDINATE, MAX_COST, MAX_ID, SPEED_LIMITS
from app.mission_states import MissionState
from app.store import Event, GraphVersion, Mission

SITE_NAME = r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$"
Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
NodeId = Annotated[int, Field(ge=0, le=MAX_ID)]
Cost = Annotated[float, Field(ge=0, le=MAX_COST)]
SpeedLimit = Annotated[float, Field(ge=SPEED_LIMITS[0], le=SPEED_LIMITS[1],
                                    description="Fraction of full speed.")]
Metadata = Annotated[dict[str, Any], Field(max_length=200)]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


# --- goals ----------------------------------------------------------------------------------


class NodeGoal(Strict):
    node: NodeId


class PointGoal(Strict):
    x: Coordinate
    y: Coordinate


class GeoGoal(Strict):
    lat: Annotated[float, Field(ge=-90, le=90)]
    lon: Annotated[float, Field(ge=-180, le=180)]


Goal = NodeGoal | PointGoal | GeoGoal
"""A goal: a node id, a map-frame point (m) or a WGS-84 lat/lon (deg); points snap to nodes."""


class ResolvedGoalOut(BaseModel):
    node: int
    x: float
    y: float
    snap_m: float
    name: str | None
    requested: dict[str, float | int]


# --- sites ----------------------------------------------------------------------------------


class SiteOut(BaseModel):
    name: str
    description: str


class Origin(BaseModel):
    lat: float
    lon: float
    alt: float


class BoundsOut(BaseModel):
    x_min: float
    x_max: float
    y_min: float
    y_max: float


class SpawnOut(BaseModel):
    x: float
    y: float
    yaw: float


class GoalNodeOut(BaseModel):
    id: int
    name: str
    x: float
    y: float
    lat: float
    lon: float


class GraphSummaryOut(BaseModel):
    nodes: int
    edges: int
    version: int | None
    warnings: int
    closed_edges: list[int]
    goals: list[GoalNodeOut]


class SiteDetail(SiteOut):
    origin: Origin
    bounds: BoundsOut
    spawn: SpawnOut
    graph: GraphSummaryOut | None
    graph_error: str | None = None


# --- graph ----------------------------------------------------------------------------------


class ProblemOut(BaseModel):
    severity: Literal["error", "warning"]
    code: str
    message: str
    feature_id: int | None
    feature_index: int | None


class ValidationOut(BaseModel):
    valid: bool
    errors: int
    warnings: int
    problems: list[ProblemOut]


class NodeCreate(Strict):
    x: Coordinate
    y: Coordinate
    metadata: Metadata | None = None


class NodeUpdate(Strict):
    x: Coordinate | None = None
    y: Coordinate | None = None
    metadata: Metadata | None = Field(None, description="Merged in; a null value drops a key.")

    @model_validator(mode="after")
    def _both_coordinates(self) -> "NodeUpdate":
        if (self.x is None) != (self.y is None):
            raise ValueError("give x and y together")
        return self


class NodeOut(BaseModel):
    id: int
    x: float
    y: float
    lat: float
    lon: float
    goal_name: str | None
    metadata: dict[str, Any]


class EdgeFields(Strict):
    cost: Cost | None = Field(None, description="Fixed cost, used when overridable is false.")
    overridable: bool | None = None
    speed_limit: SpeedLimit | None = None
    penalty: Cost | None = None
    metadata: Metadata | None = None


class EdgeCreate(EdgeFields):
    startid: NodeId
    endid: NodeId
    both_ways: bool = Field(False, description="Also add the edge from endid to startid.")


class EdgeUpdate(EdgeFields):
    pass


class EdgeOut(BaseModel):
    id: int
    startid: int
    endid: int
    length_m: float
    cost: float
    closed: bool
    metadata: dict[str, Any]


class SavedOut(BaseModel):
    version: int | None
    nodes: int
    edges: int
    problems: list[ProblemOut]


class NodeSavedOut(SavedOut):
    node: NodeOut


class EdgesSavedOut(SavedOut):
    changed: list[EdgeOut]


class DeletedOut(SavedOut):
    deleted_edges: list[int]


class GraphVersionOut(BaseModel):
    version: int
    created_at: datetime
    reason: str
    sha256: str
    size: int

    @classmethod
    def of(cls, v: GraphVersion) -> "GraphVersionOut":
        return cls(version=v.version, created_at=v.created_at, reason=v.reason,
                   sha256=v.sha256, size=v.size)


# --- routes ---------------------------------------------------------------------------------


class RouteRequest(Strict):
    start: Goal | None = Field(None, description="Default: the site's spawn point.")
    goal: Goal
    via: list[Goal] = Field(default_factory=list, max_length=50)
    method: Literal["astar", "dijkstra", "networkx"] = "astar"


class RouteOut(BaseModel):
    start: ResolvedGoalOut
    goal: ResolvedGoalOut
    nodes: list[int]
    edges: list[int]
    points: list[list[float]]
    length_m: float
    cost: float
    eta_s: float


# --- missions -------------------------------------------------------------------------------


class MissionCreate(Strict):
    site: Annotated[str, Field(pattern=SITE_NAME)]
    goals: list[Goal] = Field(min_length=1, max_length=100)


class GoalsAdd(Strict):
    goals: list[Goal] = Field(min_length=1, max_length=100)


class PlanOut(BaseModel):
    start_node: int | None = None
    nodes: list[int] = []
    edges: list[int] = []
    points: list[list[float]] = []
    length_m: float = 0.0
    cost: float = 0.0
    eta_s: float = 0.0
    graph_version: int | None = None


class MissionOut(BaseModel):
    id: int
    site: str
    state: MissionState
    goals: list[ResolvedGoalOut]
    plan: PlanOut
    summary: dict[str, Any]
    created_at: datetime
    updated_at: datetime
    started_at: datetime | None
    finished_at: datetime | None

    @classmethod
    def of(cls, m: Mission) -> "MissionOut":
        return cls(id=m.id, site=m.site, state=m.state, goals=m.goals, plan=m.plan,
                   summary=m.summary, created_at=m.created_at, updated_at=m.updated_at,
                   started_at=m.started_at, finished_at=m.finished_at)


class MissionsOut(BaseModel):
    data: list[MissionOut]
    count: int


class EventOut(BaseModel):
    id: int
    created_at: datetime
    t: float | None
    kind: str
    message: str
    data: dict[str, Any]

    @classmethod
    def of(cls, e: Event) -> "EventOut":
        return cls(id=e.id, created_at=e.created_at, t=e.t, kind=e.kind, message=e.message,
                   data=e.data)


class TelemetryOut(BaseModel):
    columns: list[str]
    rows: list[list[float | None]]
    """Time first; null where a value was not finite."""
    count: int
    """Rows stored in all (the answer may hold a thinned-out subset)."""


class ErrorOut(BaseModel):
    detail: str
    problems: list[ProblemOut] = []
