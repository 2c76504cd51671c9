"""API input and output schemas (kept apart from the store's rows and the graph's features)."""

import json
from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field

from app.autonomy.graph import MAX_COORDINATE, MAX_COST, MAX_ID, MAX_NAME, SPEED_LIMITS
from app.mission_states import MissionState
from app.store import Event, GraphVersion, Mission

SITE_NAME = r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$"
Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
def _integral(value: Any) -> Any:
    """JSON has one number type: 2.0 is the integer 2 (and JSON Schema agrees); 2.5 is not."""
    return int(value) if type(value) is float and value.is_integer() else value


NodeId = Annotated[int, Field(ge=0, le=MAX_ID), BeforeValidator(_integral)]
Cost = Annotated[float, Field(ge=0, le=MAX_COST)]
SpeedLimit = Annotated[float, Field(ge=SPEED_LIMITS[0], le=SPEED_LIMITS[1],
                                    description="Fraction of full speed.")]
MAX_TEXT = 2000  # characters in any other text of a metadata value (a description, say)
MAX_METADATA_BYTES = 64 * 1024
Name = Annotated[str, Field(min_length=1, max_length=MAX_NAME)]


def _bounded_metadata(meta: dict[str, Any]) -> dict[str, Any]:
    """A goal name is a text of 1 to MAX_NAME characters (null drops it), other texts are at
    most MAX_TEXT characters, nesting at most 8 deep, and all of it at most 64 KiB as JSON."""
    name = meta.get("name")
    if name is not None and not (isinstance(name, str) and 1 <= len(name) <= MAX_NAME):
        raise ValueError(f"metadata.name must be a text of 1 to {MAX_NAME} characters")
    stack = [(meta, 0)]
    while stack:
        value, depth = stack.pop()
        if depth > 8:
            raise ValueError("metadata is nested more than 8 deep")
        if isinstance(value, str) and len(value) > MAX_TEXT:
            raise ValueError(f"metadata texts are at most {MAX_TEXT} characters")
        if isinstance(value, dict):
            stack += [(k, depth) for k in value] + [(v, depth + 1) for v in value.values()]
        elif isinstance(value, list):
            stack += [(v, depth + 1) for v in value]
    if len(json.dumps(meta)) > MAX_METADATA_BYTES:
        raise ValueError(f"metadata is larger than {MAX_METADATA_BYTES} bytes as JSON")
    return meta


NAME_SCHEMA = {"anyOf": [{"type": "string", "minLength": 1, "maxLength": MAX_NAME},
                         {"type": "null"}]}
Metadata = Annotated[
    dict[Annotated[str, Field(min_length=1, max_length=100)], Any],
    Field(max_length=200, description=f"Free-form; `name` (1 to {MAX_NAME} characters) makes "
          f"a node a goal; texts at most {MAX_TEXT} characters, 64 KiB in all.",
          json_schema_extra={"properties": {"name": NAME_SCHEMA}}),
    AfterValidator(_bounded_metadata)]


def _edge_numbers(meta: dict[str, Any]) -> dict[str, Any]:
    """`speed_limit` and `penalty` are what routing reads: numbers in range, or null."""
    for key, (low, high) in (("speed_limit", SPEED_LIMITS), ("penalty", (0, MAX_COST))):
        value = meta.get(key)
        if value is not None and not (type(value) in (int, float) and low <= value <= high):
            raise ValueError(f"metadata.{key} must be a number in [{low:g}, {high:g}]")
    return meta


def _number_or_null(low: float, high: float) -> dict:
    return {"anyOf": [{"type": "number", "minimum": low, "maximum": high}, {"type": "null"}]}


EdgeMetadata = Annotated[
    Metadata, Field(json_schema_extra={"properties": {
        "name": NAME_SCHEMA, "speed_limit": _number_or_null(*SPEED_LIMITS),
        "penalty": _number_or_null(0, MAX_COST)}}),
    AfterValidator(_edge_numbers)]


class Strict(BaseModel):
    """Input: unknown fields refused, and no coercion (`false` is not the number 0)."""

    model_config = ConfigDict(extra="forbid", strict=True)


# --- goals ----------------------------------------------------------------------------------


class NodeGoal(Strict):
    node: NodeId


class PointGoal(Strict):
    x: Coordinate
    y: Coordinate


class GeoGoal(Strict):
    lat: Annotated[float, Field(ge=-90, le=90)]
    lon: Annotated[float, Field(ge=-180, le=180)]


class NameGoal(Strict):
    name: Name = Field(description="A goal node's name (case and spacing aside).")


Goal = NodeGoal | NameGoal | PointGoal | GeoGoal
"""A goal: a node id, a goal name, a map-frame point (m) or a WGS-84 lat/lon (deg); points
snap to the nearest node."""


class ResolvedGoalOut(BaseModel):
    node: int
    x: float
    y: float
    snap_m: float
    name: str | None
    requested: dict[str, float | int | str]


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
    x: Coordinate | None = Field(None, description="New x (m); the y stays unless given.")
    y: Coordinate | None = Field(None, description="New y (m); the x stays unless given.")
    metadata: Metadata | None = Field(None, description="Merged in; a null value drops a key.")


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
    metadata: EdgeMetadata | None = None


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


class AvoidedEdge(BaseModel):
    edge: int
    reason: str


class RouteOut(BaseModel):
    start: ResolvedGoalOut
    goal: ResolvedGoalOut
    nodes: list[int]
    edges: list[int]
    points: list[list[float]]
    length_m: float
    cost: float
    eta_s: float
    avoided: list[AvoidedEdge] = Field(
        default_factory=list, description="Edges beyond the LLC's measured limits that the "
        "route would have taken without them (they are closed for routing).")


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
    avoided: list[AvoidedEdge] = []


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


class ValidationErrorOut(BaseModel):
    loc: list[str | int]
    msg: str
    type: str
    input: Any = None
    ctx: dict[str, Any] | None = None


class UnprocessableOut(BaseModel):
    """A 422 answer: the request's own errors (a list, as FastAPI gives them) or, for a request
    that is well-formed but cannot be carried out, what is wrong (a text, with the graph's
    problems where there are any)."""

    detail: str | list[ValidationErrorOut]
    problems: list[ProblemOut] = []
