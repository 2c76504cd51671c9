"""A site's navigation graph: read, replace, edit node by node and edge by edge, versions.

Every change is validated before it is saved (errors: 422 with the problems, nothing written),
written atomically, and recorded as a new version; restoring a version is a change too.
"""

import json
import math
from collections.abc import Callable
from typing import Annotated, Any, TypeVar

from fastapi import APIRouter, Body, HTTPException, Response, status

from app.api.responses import GRAPH_EDIT
from app.autonomy.graph import Edge, GraphProblem, NavGraph, Node, dumps_graph, validate_text
from app.deps import GraphsDep, SiteDep, SiteGraphDep, VersionNo
from app.schemas import (
    DeletedOut,
    EdgeCreate,
    EdgeFields,
    EdgeOut,
    EdgesSavedOut,
    EdgeUpdate,
    GraphVersionOut,
    NodeCreate,
    NodeOut,
    NodeSavedOut,
    NodeUpdate,
    ProblemOut,
    SavedOut,
    ValidationOut,
)
from app.site_graphs import SiteGraph, SiteGraphs
from sim.site import Site

router = APIRouter(prefix="/sites/{site}/graph", tags=["graph"], responses=GRAPH_EDIT)
GEOJSON = "application/geo+json"
T = TypeVar("T")
GraphDocument = Annotated[dict[str, Any], Body(
    description="A Nav2 Route Server GeoJSON FeatureCollection (as a whole graph it needs "
                "nodes and edges).",
    examples=[{"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"id": 1}, "geometry": {
            "type": "Point", "coordinates": [0.0, 0.0]}},
        {"type": "Feature", "properties": {"id": 2}, "geometry": {
            "type": "Point", "coordinates": [10.0, 0.0]}},
        {"type": "Feature", "properties": {"id": 3, "startid": 1, "endid": 2}, "geometry": {
            "type": "LineString", "coordinates": [[0.0, 0.0], [10.0, 0.0]]}}]}])]


def problems_out(problems: list[GraphProblem]) -> list[ProblemOut]:
    return [ProblemOut(**p.__dict__) for p in problems]


def node_out(sg: SiteGraph, node: Node) -> NodeOut:
    lat, lon = sg.site.origin.to_geo(node.x, node.y)
    return NodeOut(id=node.id, x=node.x, y=node.y, lat=lat, lon=lon, goal_name=node.goal_name,
                   metadata=node.metadata)


def edge_out(sg: SiteGraph, edge: Edge) -> EdgeOut:
    a, b = sg.graph.nodes[edge.start], sg.graph.nodes[edge.end]
    return EdgeOut(id=edge.id, startid=edge.start, endid=edge.end,
                   length_m=math.hypot(b.x - a.x, b.y - a.y), cost=sg.graph.cost(edge),
                   closed=edge.id in sg.router.closed_edges, metadata=edge.metadata)


def saved_out(sg: SiteGraph) -> dict:
    return {"version": sg.version, "nodes": len(sg.graph.nodes), "edges": len(sg.graph.edges),
            "problems": problems_out(sg.problems)}


def _edit(graphs: SiteGraphs, site: Site, change: Callable[[NavGraph], T],
          reason: str) -> tuple[SiteGraph, T]:
    """Run an edit; unknown ids are 404 (GraphRejected is 422, GraphWouldEmpty 409, see
    app.main)."""
    try:
        return graphs.edit(site.name, change, reason)
    except KeyError as err:
        raise HTTPException(404, str(err.args[0]) if err.args else "not found") from None


# --- the whole graph --------------------------------------------------------------------------


@router.get("", response_class=Response,
            responses={200: {"content": {GEOJSON: {}}, "description": "The graph file."}})
def get_graph(sg: SiteGraphDep) -> Response:
    """The graph as Nav2 GeoJSON (exactly as saved)."""
    return Response(dumps_graph(sg.graph), media_type=GEOJSON)


@router.put("", response_model=SavedOut)
def replace_graph(site: SiteDep, graphs: GraphsDep, doc: GraphDocument) -> SavedOut:
    """Replace the whole graph (validated; the previous one stays as a version). A graph
    without nodes or without edges is refused, as Nav2 refuses it."""
    saved = graphs.replace(site.name, doc, reason="replaced through the API")
    return SavedOut(**saved_out(saved))


@router.post("/validate", response_model=ValidationOut)
def validate_graph(site: SiteDep, doc: GraphDocument) -> ValidationOut:
    """Check a graph document as a replacement of this site's graph, without saving it: the
    problems a PUT would report (and refuse it for, if there are errors)."""
    return validation_out(validate_text(json.dumps(doc)))


@router.get("/problems", response_model=ValidationOut)
def graph_problems(sg: SiteGraphDep) -> ValidationOut:
    """The warnings of the saved graph (a saved graph has no errors)."""
    return validation_out(sg.problems)


def validation_out(problems: list[GraphProblem]) -> ValidationOut:
    errors = sum(p.severity == "error" for p in problems)
    return ValidationOut(valid=errors == 0, errors=errors, warnings=len(problems) - errors,
                         problems=problems_out(problems))


# --- nodes ------------------------------------------------------------------------------------


@router.get("/nodes", response_model=list[NodeOut])
def list_nodes(sg: SiteGraphDep) -> list[NodeOut]:
    return [node_out(sg, n) for n in sg.graph.nodes.values()]


@router.get("/nodes/{node_id}", response_model=NodeOut)
def get_node(sg: SiteGraphDep, node_id: int) -> NodeOut:
    node = sg.graph.nodes.get(node_id)
    if node is None:
        raise HTTPException(404, f"no node {node_id}")
    return node_out(sg, node)


@router.post("/nodes", response_model=NodeSavedOut, status_code=status.HTTP_201_CREATED)
def add_node(site: SiteDep, graphs: GraphsDep, body: NodeCreate) -> NodeSavedOut:
    saved, node = _edit(graphs, site, lambda g: g.add_node(body.x, body.y, body.metadata),
                        "add node")
    return NodeSavedOut(**saved_out(saved), node=node_out(saved, saved.graph.nodes[node.id]))


@router.patch("/nodes/{node_id}", response_model=NodeSavedOut)
def update_node(site: SiteDep, graphs: GraphsDep, node_id: int,
                body: NodeUpdate) -> NodeSavedOut:
    """Move a node (x, y or both; its edges follow) and/or merge its metadata."""
    def change(g: NavGraph) -> None:
        if node_id not in g.nodes:
            raise KeyError(f"no node {node_id}")
        node = g.nodes[node_id]
        if body.x is not None or body.y is not None:
            g.move_node(node_id, node.x if body.x is None else body.x,
                        node.y if body.y is None else body.y)
        if body.metadata:
            g.update_node_metadata(node_id, body.metadata)

    saved, _ = _edit(graphs, site, change, f"update node {node_id}")
    return NodeSavedOut(**saved_out(saved), node=node_out(saved, saved.graph.nodes[node_id]))


@router.delete("/nodes/{node_id}", response_model=DeletedOut)
def delete_node(site: SiteDep, graphs: GraphsDep, node_id: int) -> DeletedOut:
    """Delete a node and every edge to or from it."""
    saved, gone = _edit(graphs, site, lambda g: g.delete_node(node_id),
                        f"delete node {node_id}")
    return DeletedOut(**saved_out(saved), deleted_edges=gone)


# --- edges ------------------------------------------------------------------------------------


@router.get("/edges", response_model=list[EdgeOut])
def list_edges(sg: SiteGraphDep) -> list[EdgeOut]:
    return [edge_out(sg, e) for e in sg.graph.edges]


@router.post("/edges", response_model=EdgesSavedOut, status_code=status.HTTP_201_CREATED)
def add_edge(site: SiteDep, graphs: GraphsDep, body: EdgeCreate) -> EdgesSavedOut:
    """Add a directed edge (and its reverse with both_ways)."""
    def change(g: NavGraph) -> list[int]:
        pairs = [(body.startid, body.endid)] + ([(body.endid, body.startid)]
                                                if body.both_ways else [])
        return [g.add_edge(a, b, body.cost, body.overridable, edge_metadata(body)).id
                for a, b in pairs]

    saved, ids = _edit(graphs, site, change, f"add edge {body.startid}->{body.endid}")
    changed = [e for e in saved.graph.edges if e.id in ids]
    return EdgesSavedOut(**saved_out(saved), changed=[edge_out(saved, e) for e in changed])


@router.patch("/edges/{edge_id}", response_model=EdgesSavedOut)
def update_edge(site: SiteDep, graphs: GraphsDep, edge_id: int,
                body: EdgeUpdate) -> EdgesSavedOut:
    """Set cost / overridable, speed limit, penalty; merge metadata (null drops a key)."""
    saved, _ = _edit(graphs, site, lambda g: g.update_edge(
        edge_id, cost=body.cost, overridable=body.overridable, metadata=edge_metadata(body)),
        f"update edge {edge_id}")
    return EdgesSavedOut(**saved_out(saved), changed=[edge_out(saved, e) for e in
                                                      saved.graph.edges_with_id(edge_id)])


@router.delete("/edges/{edge_id}", response_model=DeletedOut)
def delete_edge(site: SiteDep, graphs: GraphsDep, edge_id: int) -> DeletedOut:
    """Delete the edge(s) with this id."""
    saved, _ = _edit(graphs, site, lambda g: g.delete_edge(edge_id), f"delete edge {edge_id}")
    return DeletedOut(**saved_out(saved), deleted_edges=[edge_id])


@router.post("/edges/{edge_id}/close", response_model=list[EdgeOut])
def close_edge(site: SiteDep, graphs: GraphsDep, edge_id: int) -> list[EdgeOut]:
    """Take an edge out of routing until reopened (run-time state, not saved to the file)."""
    return _set_closed(site, graphs, edge_id, True)


@router.post("/edges/{edge_id}/reopen", response_model=list[EdgeOut])
def reopen_edge(site: SiteDep, graphs: GraphsDep, edge_id: int) -> list[EdgeOut]:
    return _set_closed(site, graphs, edge_id, False)


def _set_closed(site: Site, graphs: SiteGraphs, edge_id: int, closed: bool) -> list[EdgeOut]:
    try:
        sg = graphs.set_closed(site.name, edge_id, closed)
    except KeyError:
        raise HTTPException(404, f"no edge {edge_id}") from None
    return [edge_out(sg, e) for e in sg.graph.edges_with_id(edge_id)]


def edge_metadata(body: EdgeFields) -> dict | None:
    meta = dict(body.metadata or {})
    if body.speed_limit is not None:
        meta["speed_limit"] = body.speed_limit
    if body.penalty is not None:
        meta["penalty"] = body.penalty
    return meta or None


# --- versions ---------------------------------------------------------------------------------


@router.get("/versions", response_model=list[GraphVersionOut])
def list_versions(site: SiteDep, graphs: GraphsDep) -> list[GraphVersionOut]:
    """Saved versions, newest first."""
    return [GraphVersionOut.of(v) for v in graphs.versions(site.name)]


@router.get("/versions/{version}", response_class=Response,
            responses={200: {"content": {GEOJSON: {}}, "description": "That version's file."}})
def get_version(site: SiteDep, graphs: GraphsDep, version: VersionNo) -> Response:
    content = graphs.store.graph_version_content(site.name, version)
    if content is None:
        raise HTTPException(404, f"site {site.name!r} has no graph version {version}")
    return Response(content, media_type=GEOJSON)


@router.post("/versions/{version}/restore", response_model=SavedOut)
def restore_version(site: SiteDep, graphs: GraphsDep, version: VersionNo) -> SavedOut:
    """Make an earlier version current again (saved as a new version)."""
    try:
        saved = graphs.restore(site.name, version)
    except KeyError as err:
        raise HTTPException(404, str(err.args[0])) from None
    return SavedOut(**saved_out(saved))
