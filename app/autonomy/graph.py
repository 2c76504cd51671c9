"""The navigation graph in the Nav2 Route Server GeoJSON format: load, validate, edit, save.

A graph file is a GeoJSON FeatureCollection. Nodes are `Point` features whose properties hold
`id` (int) and optionally `frame`, `metadata`, `operations`; edges are `LineString` or
`MultiLineString` features with `id`, `startid`, `endid` and optionally `cost`, `overridable`,
`metadata`, `operations`. Edges are directed. Coordinates are map-frame metres [x, y].

Every feature is kept as the dict it was read from, so that unknown fields, the top-level `name`
and `crs` and the feature order all survive a load-save round trip; edits change only the fields
they are about.

Validation reports every problem with the feature's id, in two grades: errors refuse the graph,
warnings load it. A file that Nav2's own loader accepts loads here: Nav2 reads an edge from its
`startid` and `endid` and never reads its coordinates, so a malformed edge geometry is a warning
(the edge runs between its nodes; the geometry is kept as it was, for the round trip), and so
are features that are neither nodes nor edges (Nav2 skips them) and a `metadata` that is not an
object (Nav2 reads any JSON value there; citynav then reads no name, speed limit or penalty).
Nav2 refuses a graph without nodes or edges; `completeness_problems` says so for a whole graph.
"""

import copy
import json
import math
import os
import secrets
import stat
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import networkx as nx

MAX_ID = 2**53 - 1  # ids are non-negative (Nav2 reads them as unsigned) and JSON-safe
MAX_COORDINATE = 1e7  # m: anything farther from the map origin is a mistake
MAX_COST = 1e12  # fixed costs and penalties; keeps route sums finite
SPEED_LIMITS = (1e-3, 1e3)  # metadata.speed_limit, a fraction of full speed
MAX_NAME = 200  # characters in a goal name (metadata.name): labels must stay labels
NODE_GEOMETRIES = ("Point",)
EDGE_GEOMETRIES = ("LineString", "MultiLineString")
Severity = Literal["error", "warning"]


@dataclass(frozen=True)
class GraphProblem:
    """One thing wrong with a graph file, tied to a feature where there is one."""

    severity: Severity
    code: str
    message: str
    feature_id: int | None = None
    feature_index: int | None = None

    def __str__(self) -> str:
        where = []
        if self.feature_id is not None:
            where.append(f"id {self.feature_id}")
        if self.feature_index is not None:
            where.append(f"feature #{self.feature_index}")
        place = f" ({', '.join(where)})" if where else ""
        return f"{self.severity}: {self.code}{place}: {self.message}"


class GraphError(ValueError):
    """A graph with errors; `problems` lists every problem found (errors and warnings)."""

    def __init__(self, problems: list[GraphProblem]):
        self.problems = problems
        errors = [p for p in problems if p.severity == "error"]
        shown = "; ".join(str(p) for p in errors[:5])
        more = f" (and {len(errors) - 5} more)" if len(errors) > 5 else ""
        super().__init__(f"{len(errors)} error(s) in graph: {shown}{more}")


@dataclass
class Node:
    """A graph node; `feature` is the GeoJSON feature it lives in (kept verbatim)."""

    id: int
    x: float
    y: float
    feature: dict

    @property
    def metadata(self) -> dict:
        return _object_or_empty(self.feature["properties"].get("metadata"))

    @property
    def name(self) -> str | None:
        """The name its metadata gives it (None when unnamed)."""
        name = self.metadata.get("name")
        return None if name is None else str(name)

    @property
    def goal_name(self) -> str | None:
        """The goal's label: its name, or "node <id>" for an unnamed goal (`goal: true`); None
        for a node that is not a goal. A named node is a goal unless `goal` is false."""
        meta = self.metadata
        if meta.get("goal") is False:
            return None
        if self.name is not None:
            return self.name
        return f"node {self.id}" if meta.get("goal") else None

    @property
    def label(self) -> str:
        """How the node reads in lists and views: "Bakery (node 65)", or "node 65"."""
        return f"{self.name} (node {self.id})" if self.name else f"node {self.id}"


@dataclass
class Edge:
    """A directed edge from `start` to `end`; `feature` is its GeoJSON feature."""

    id: int
    start: int
    end: int
    feature: dict

    @property
    def properties(self) -> dict:
        return self.feature["properties"]

    @property
    def metadata(self) -> dict:
        return _object_or_empty(self.properties.get("metadata"))

    @property
    def geometry_ok(self) -> bool:
        """Whether its own coordinates are a usable line (else it runs between its nodes)."""
        return _edge_lines(self.feature) is not None


def edge_cost(edge: Edge, start: Node, end: Node) -> float:
    """Edge cost as Nav2's default scorers give it.

    A fixed `cost` is used as is when `overridable` is false; otherwise the cost is the
    straight-line distance between the end nodes divided by `metadata.speed_limit` (a fraction
    of full speed, default 1), plus `metadata.penalty` (default 0).
    """
    props = edge.properties
    if props.get("overridable", True) is False and props.get("cost") is not None:
        return float(props["cost"])
    meta = edge.metadata
    length = math.hypot(end.x - start.x, end.y - start.y)
    return length / float(meta.get("speed_limit", 1.0)) + float(meta.get("penalty", 0.0))


class NavGraph:
    """A loaded graph: the document, its nodes by id and its edges in file order."""

    def __init__(self, doc: dict, nodes: dict[int, Node], edges: list[Edge]):
        self.doc = doc
        self.nodes = nodes
        self.edges = edges

    @property
    def features(self) -> list:
        return self.doc["features"]

    @property
    def name(self) -> str | None:
        return self.doc.get("name")

    def copy(self) -> "NavGraph":
        graph, problems = parse_graph(copy.deepcopy(self.doc))
        if graph is None:
            raise GraphError(problems)
        return graph

    def edges_with_id(self, edge_id: int) -> list[Edge]:
        return [e for e in self.edges if e.id == edge_id]

    def edges_between(self, a: int, b: int) -> list[Edge]:
        """Edges a->b and b->a."""
        return [e for e in self.edges if {e.start, e.end} == {a, b}]

    def cost(self, edge: Edge) -> float:
        return edge_cost(edge, self.nodes[edge.start], self.nodes[edge.end])

    def polyline(self, edge: Edge) -> list[tuple[float, float]]:
        """The edge's path in map metres: its own line, or its nodes' positions where its
        geometry is malformed (as Nav2, which reads only startid and endid)."""
        lines = _edge_lines(edge.feature)
        if lines is None:
            a, b = self.nodes[edge.start], self.nodes[edge.end]
            return [(a.x, a.y), (b.x, b.y)]
        return [(float(p[0]), float(p[1])) for line in lines for p in line]

    def goals(self) -> dict[int, str]:
        """Goal node ids and their names."""
        return {n.id: n.goal_name for n in self.nodes.values() if n.goal_name is not None}

    def next_id(self) -> int:
        """A fresh id, unused by any node or edge."""
        ids = [*self.nodes, *(e.id for e in self.edges)]
        return max(ids, default=-1) + 1

    # --- edits: each keeps the document and the indexes in step ---------------------------

    def add_node(self, x: float, y: float, metadata: dict | None = None,
                 node_id: int | None = None) -> Node:
        node_id = self.next_id() if node_id is None else node_id
        if node_id in self.nodes:
            raise KeyError(f"node {node_id} exists already")
        props: dict = {"id": node_id, "frame": "map"}
        if metadata:
            props["metadata"] = dict(metadata)
        feature = {"type": "Feature", "properties": props,
                   "geometry": {"type": "Point", "coordinates": [float(x), float(y)]}}
        last_node = max((i for i, f in enumerate(self.features) if _geometry_type(f) == "Point"),
                        default=-1)
        self.features.insert(last_node + 1, feature)
        node = Node(node_id, float(x), float(y), feature)
        self.nodes[node_id] = node
        return node

    def move_node(self, node_id: int, x: float, y: float) -> None:
        """Move a node; the end points of its edges' polylines follow."""
        node = self._node(node_id)
        coords = node.feature["geometry"]["coordinates"]
        coords[0], coords[1] = float(x), float(y)
        node.x, node.y = float(x), float(y)
        for edge in self.edges:
            if node_id in (edge.start, edge.end):
                _set_edge_end_points(edge, self.nodes[edge.start], self.nodes[edge.end])

    def delete_node(self, node_id: int) -> list[int]:
        """Delete a node and its edges; returns the ids of the edges removed."""
        node = self._node(node_id)
        gone = [e for e in self.edges if node_id in (e.start, e.end)]
        self._remove_features([node.feature, *(e.feature for e in gone)])
        del self.nodes[node_id]
        self.edges = [e for e in self.edges if e not in gone]
        return [e.id for e in gone]

    def add_edge(self, start: int, end: int, cost: float | None = None,
                 overridable: bool | None = None, metadata: dict | None = None,
                 edge_id: int | None = None) -> Edge:
        a, b = self._node(start), self._node(end)
        edge_id = self.next_id() if edge_id is None else edge_id
        props: dict = {"id": edge_id, "startid": start, "endid": end}
        if cost is not None:
            props["cost"] = float(cost)
        if overridable is not None:
            props["overridable"] = bool(overridable)
        if metadata:
            props["metadata"] = dict(metadata)
        kind = next((_geometry_type(e.feature) for e in self.edges), "LineString")
        line = [[a.x, a.y], [b.x, b.y]]
        coords = [line] if kind == "MultiLineString" else line
        feature = {"type": "Feature", "properties": props,
                   "geometry": {"type": kind, "coordinates": coords}}
        self.features.append(feature)
        edge = Edge(edge_id, start, end, feature)
        self.edges.append(edge)
        return edge

    def delete_edge(self, edge_id: int) -> int:
        """Delete every edge with this id; returns how many were removed."""
        gone = self.edges_with_id(edge_id)
        if not gone:
            raise KeyError(f"no edge {edge_id}")
        self._remove_features([e.feature for e in gone])
        self.edges = [e for e in self.edges if e.id != edge_id]
        return len(gone)

    def update_edge(self, edge_id: int, *, cost: float | None = None,
                    overridable: bool | None = None, metadata: dict | None = None) -> list[Edge]:
        """Set `cost` / `overridable` and merge `metadata` (a None value removes a key)."""
        edges = self.edges_with_id(edge_id)
        if not edges:
            raise KeyError(f"no edge {edge_id}")
        for edge in edges:
            props = edge.properties
            if cost is not None:
                props["cost"] = float(cost)
            if overridable is not None:
                props["overridable"] = bool(overridable)
            if metadata:
                _merge_metadata(props, metadata)
        return edges

    def update_node_metadata(self, node_id: int, metadata: dict) -> None:
        _merge_metadata(self._node(node_id).feature["properties"], metadata)

    def _node(self, node_id: int) -> Node:
        try:
            return self.nodes[node_id]
        except KeyError:
            raise KeyError(f"no node {node_id}") from None

    def _remove_features(self, features: list[dict]) -> None:
        drop = {id(f) for f in features}
        self.doc["features"] = [f for f in self.features if id(f) not in drop]


# --- reading ---------------------------------------------------------------------------------


def parse_graph(doc: object) -> tuple[NavGraph | None, list[GraphProblem]]:
    """Index a decoded GeoJSON document; returns (graph or None if it has errors, problems)."""
    problems: list[GraphProblem] = []
    if not isinstance(doc, dict) or doc.get("type") != "FeatureCollection":
        return None, [_error("not-a-feature-collection",
                             "the document must be a GeoJSON object with "
                             '"type": "FeatureCollection"')]
    features = doc.get("features")
    if not isinstance(features, list):
        return None, [_error("no-features", 'the document needs a "features" list')]
    nodes: dict[int, Node] = {}
    edges: list[Edge] = []
    for index, feature in enumerate(features):
        item = _read_feature(feature, index, problems)
        if isinstance(item, Node):
            if item.id in nodes:
                problems.append(_error("duplicate-node-id", f"node id {item.id} is used twice",
                                       item.id, index))
            else:
                nodes[item.id] = item
        elif isinstance(item, Edge):
            edges.append(item)
    _check_edges(nodes, edges, features, problems)
    if any(p.severity == "error" for p in problems):
        return None, problems
    graph = NavGraph(doc, nodes, edges)
    problems.extend(_connectivity_warnings(graph))
    return graph, problems


def validate_text(text: str | bytes) -> list[GraphProblem]:
    """Every problem in a graph file's text, as a whole graph (see `completeness_problems`);
    never raises."""
    try:
        doc = json.loads(text, parse_constant=_no_constant)
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        return [_error("invalid-json", f"not valid JSON: {err}")]
    graph, problems = parse_graph(doc)
    return problems if graph is None else completeness_problems(graph) + problems


def completeness_problems(graph: NavGraph) -> list[GraphProblem]:
    """Errors for a graph that cannot be a site's whole graph: Nav2 refuses a graph without
    nodes or without edges."""
    problems = []
    if not graph.nodes:
        problems.append(_error("no-nodes", "the graph has no nodes (Point features)"))
    if not graph.edges:
        problems.append(_error("no-edges", "the graph has no edges (LineString or "
                               "MultiLineString features with startid and endid)"))
    return problems


def read_graph(text: str | bytes) -> tuple[NavGraph, list[GraphProblem]]:
    """Parse a graph file's text; raises GraphError when it has errors, returns warnings."""
    try:
        doc = json.loads(text, parse_constant=_no_constant)
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise GraphError([_error("invalid-json", f"not valid JSON: {err}")]) from err
    graph, problems = parse_graph(doc)
    if graph is None:
        raise GraphError(problems)
    return graph, problems


def load_graph(path: str | Path) -> NavGraph:
    """Read a graph file; raises GraphError (errors) or OSError."""
    return read_graph(Path(path).read_bytes())[0]


def check_graph(graph: NavGraph) -> list[GraphProblem]:
    """Re-validate an edited graph from scratch (as if it were read from its saved text)."""
    return parse_graph(json.loads(dumps_graph(graph)))[1]


# --- writing ---------------------------------------------------------------------------------


def dumps_graph(graph: NavGraph) -> str:
    """The file text: one feature per line, so that diffs stay readable."""
    head = {k: v for k, v in graph.doc.items() if k != "features"}
    parts = [json.dumps(head, ensure_ascii=False)[:-1]]
    if head:
        parts.append(", ")
    rows = ",\n".join(json.dumps(f, ensure_ascii=False) for f in graph.features)
    parts.append(f'"features": [\n{rows}\n]}}\n' if rows else '"features": []}\n')
    return "".join(parts)


def write_atomic(path: Path, text: str) -> None:
    """Write through a temporary file in the same folder and `os.replace`: all or nothing.

    The file keeps its permission bits; a new file gets those of any new file (0666 less the
    umask), not the 0600 of a private temporary file.
    """
    path = Path(path)
    try:
        mode: int | None = stat.S_IMODE(path.stat().st_mode)
    except FileNotFoundError:
        mode = None
    tmp = path.parent / f".{path.name}.{secrets.token_hex(6)}.tmp"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            if mode is not None:
                os.fchmod(fh.fileno(), mode)
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def save_graph(graph: NavGraph, path: str | Path) -> None:
    """Validate, then write atomically; refuses (GraphError) a graph with errors."""
    problems = check_graph(graph)
    if any(p.severity == "error" for p in problems):
        raise GraphError(problems)
    write_atomic(Path(path), dumps_graph(graph))


# --- helpers ---------------------------------------------------------------------------------


def _error(code: str, message: str, fid: int | None = None,
           index: int | None = None) -> GraphProblem:
    return GraphProblem("error", code, message, fid, index)


def _warning(code: str, message: str, fid: int | None = None,
             index: int | None = None) -> GraphProblem:
    return GraphProblem("warning", code, message, fid, index)


def _geometry_type(feature: object) -> str | None:
    geometry = feature.get("geometry") if isinstance(feature, dict) else None
    return geometry.get("type") if isinstance(geometry, dict) else None


def _no_constant(name: str) -> float:
    """json.loads hook: NaN and Infinity are not JSON (Python's reader takes them)."""
    raise json.JSONDecodeError(f"{name} is not a JSON number", name, 0)


def _is_int(value: object) -> bool:
    """A usable id: a JSON integer in [0, MAX_ID] (not bool, which is an int too); written as
    2.0 too, as some GIS tools write numbers (Nav2's reader takes those)."""
    if type(value) is float and value.is_integer():
        value = int(value)
    return type(value) is int and 0 <= value <= MAX_ID


def _is_number(value: object) -> bool:
    return type(value) in (int, float) and math.isfinite(value)


def _is_position(value: object) -> bool:
    if type(value) is not list or len(value) < 2:
        return False
    return all(type(c) in (int, float) and abs(c) <= MAX_COORDINATE for c in value)


def _read_feature(feature: object, index: int, problems: list) -> Node | Edge | None:
    if not isinstance(feature, dict):
        problems.append(_error("not-a-feature", "a feature must be a JSON object", None, index))
        return None
    props = feature.get("properties")
    fid = props.get("id") if isinstance(props, dict) else None
    kind = _geometry_type(feature)
    if kind is not None and kind not in NODE_GEOMETRIES + EDGE_GEOMETRIES:
        problems.append(_warning("ignored-geometry",  # Nav2 skips these: no id needed
                                 f"geometry {kind!r} is neither a node nor an edge; kept as is",
                                 int(fid) if _is_int(fid) else None, index))
        return None
    if fid is None:
        problems.append(_error("missing-id", 'feature has no "properties.id"', None, index))
        return None
    if not _is_int(fid):
        problems.append(_error("invalid-id", f"id must be an integer in [0, {MAX_ID}], got "
                               f"{fid!r}", None, index))
        return None
    fid = int(fid)
    if "metadata" in props and not isinstance(props["metadata"], dict):
        problems.append(_warning("metadata-not-object", "metadata is not an object: no name, "
                                 "speed limit or penalty is read from it (kept as is)",
                                 fid, index))
    if "operations" in props and not isinstance(props["operations"], dict | list):
        problems.append(_error("invalid-operations", "operations must be an object or a list",
                               fid, index))
    _check_name(props, fid, index, problems)
    coords = feature["geometry"].get("coordinates") if kind else None
    if kind in NODE_GEOMETRIES:
        if not _is_position(coords):
            problems.append(_error("invalid-coordinates", "node needs numeric coordinates [x, y] "
                                   f"within {MAX_COORDINATE:g} m", fid, index))
            return None
        frame = props.get("frame")
        if frame not in (None, "map"):
            problems.append(_warning("frame", f"frame {frame!r} read as map-frame metres",
                                     fid, index))
        return Node(fid, float(coords[0]), float(coords[1]), feature)
    if kind in EDGE_GEOMETRIES:
        if _edge_lines(feature) is None:
            problems.append(_warning("edge-geometry", f"{kind} coordinates are not a line of "
                                     "numeric [x, y] points: the edge runs straight between "
                                     "its nodes (the geometry is kept as it is)", fid, index))
        return _read_edge(props, fid, index, feature, problems)
    problems.append(_error("invalid-coordinates", "feature has no geometry", fid, index))
    return None


def _check_name(props: dict, fid: int, index: int, problems: list) -> None:
    meta = props.get("metadata")
    name = meta.get("name") if isinstance(meta, dict) else None
    if name is not None and (isinstance(name, dict | list) or len(str(name)) > MAX_NAME):
        problems.append(_error("invalid-name", f"metadata.name must be a text of at most "
                               f"{MAX_NAME} characters, got {_short(name)}", fid, index))


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 40 else f"{text[:30]}... ({len(text)} characters)"


def _edge_lines(feature: dict) -> list | None:
    """An edge feature's lines of positions, or None where its geometry is malformed."""
    geometry = feature.get("geometry")
    coords = geometry.get("coordinates") if isinstance(geometry, dict) else None
    lines = coords if _geometry_type(feature) == "MultiLineString" else [coords]
    ok = isinstance(lines, list) and lines and all(
        isinstance(line, list) and len(line) >= 2 and all(_is_position(p) for p in line)
        for line in lines)
    return lines if ok else None


def _object_or_empty(value: object) -> dict:
    return value if isinstance(value, dict) else {}


def _read_edge(props: dict, fid: int, index: int, feature: dict,
               problems: list) -> Edge | None:
    ends = []
    for key in ("startid", "endid"):
        value = props.get(key)
        if not _is_int(value):
            problems.append(_error(f"missing-{key}", f"edge needs an integer {key} in "
                                   f"[0, {MAX_ID}], got {value!r}", fid, index))
        ends.append(value)
    cost = props.get("cost")
    if cost is not None and not _is_number(cost):
        problems.append(_error("invalid-cost", f"cost must be a number, got {cost!r}",
                               fid, index))
    elif cost is not None and not 0 <= cost <= MAX_COST:
        message = f"cost must be in [0, {MAX_COST:g}], got {cost!r}"
        if props.get("overridable", True) is False:
            problems.append(_error("invalid-cost", message, fid, index))
        else:  # an overridable cost is not used (Nav2's scorers do the same)
            problems.append(_warning("ignored-cost", f"{message}; not used, as the edge is "
                                     "overridable", fid, index))
    if "overridable" in props and not isinstance(props["overridable"], bool):
        problems.append(_error("invalid-overridable", "overridable must be true or false",
                               fid, index))
    meta = props.get("metadata")
    if isinstance(meta, dict):
        low, high = SPEED_LIMITS
        speed = meta.get("speed_limit", 1.0)
        if not (_is_number(speed) and low <= speed <= high):
            problems.append(_error("invalid-speed-limit", "metadata.speed_limit must be a number "
                                   f"in [{low:g}, {high:g}], got {speed!r}", fid, index))
        penalty = meta.get("penalty", 0.0)
        if not (_is_number(penalty) and 0 <= penalty <= MAX_COST):
            problems.append(_error("invalid-penalty", "metadata.penalty must be a number in "
                                   f"[0, {MAX_COST:g}], got {penalty!r}", fid, index))
    if not all(_is_int(v) for v in ends):
        return None
    return Edge(fid, int(ends[0]), int(ends[1]), feature)


def _check_edges(nodes: dict[int, Node], edges: list[Edge], features: list,
                 problems: list) -> None:
    index_of = {id(f): i for i, f in enumerate(features)}
    counts = Counter(e.id for e in edges)
    reported: set[int] = set()
    for edge in edges:
        index = index_of[id(edge.feature)]
        for key, end in (("startid", edge.start), ("endid", edge.end)):
            if end not in nodes:
                problems.append(_error("dangling-edge", f"{key} {end} is not a node",
                                       edge.id, index))
        if counts[edge.id] > 1 and edge.id not in reported:
            reported.add(edge.id)
            problems.append(_warning("duplicate-edge-id",
                                     f"edge id {edge.id} is used by {counts[edge.id]} edges",
                                     edge.id, index))
        if edge.start == edge.end:
            problems.append(_warning("self-loop", f"edge starts and ends at node {edge.start}",
                                     edge.id, index))


def _connectivity_warnings(graph: NavGraph) -> list[GraphProblem]:
    """Nodes outside the largest strongly connected part, and the goals among them."""
    if len(graph.nodes) < 2:
        return []
    digraph = nx.DiGraph()
    digraph.add_nodes_from(graph.nodes)
    digraph.add_edges_from((e.start, e.end) for e in graph.edges if e.start != e.end)
    main = max(nx.strongly_connected_components(digraph), key=len)
    seed = next(iter(main))
    reached = nx.descendants(digraph, seed) | {seed}
    reaching = nx.ancestors(digraph, seed) | {seed}
    index_of = {id(f): i for i, f in enumerate(graph.features)}
    problems = []
    for node_id, node in graph.nodes.items():
        if node_id in main:
            continue
        can_reach, is_reached = node_id in reaching, node_id in reached
        if not can_reach and not is_reached:
            why = "is cut off from the rest of the graph (no path in or out)"
        elif not is_reached:
            why = "cannot be reached from the rest of the graph"
        else:
            why = "cannot reach the rest of the graph (a dead end)"
        index = index_of[id(node.feature)]
        problems.append(_warning("disconnected-node", f"node {node_id} {why}", node_id, index))
        if node.goal_name is not None:
            problems.append(_warning("unreachable-goal", f"goal {node.goal_name!r} {why}",
                                     node_id, index))
    return problems


def _set_edge_end_points(edge: Edge, start: Node, end: Node) -> None:
    """Move the end points of the edge's line; a malformed geometry is left as it was."""
    lines = _edge_lines(edge.feature)
    if lines is None:
        return
    geometry = edge.feature["geometry"]
    lines = geometry["coordinates"]
    line_first = lines[0] if geometry["type"] == "MultiLineString" else lines
    line_last = lines[-1] if geometry["type"] == "MultiLineString" else lines
    line_first[0][:2] = [start.x, start.y]
    line_last[-1][:2] = [end.x, end.y]


def _merge_metadata(props: dict, updates: dict) -> None:
    meta = dict(_object_or_empty(props.get("metadata")))
    for key, value in updates.items():
        if value is None:
            meta.pop(key, None)
        else:
            meta[key] = value
    if meta:
        props["metadata"] = meta
    else:
        props.pop("metadata", None)
