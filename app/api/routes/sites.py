"""Sites: the folders under maps/, with their bounds, origin and graph summary."""

from fastapi import APIRouter

from app.api.responses import INVALID, SITE
from app.autonomy.graph import GraphError
from app.deps import GraphsDep, SiteDep
from app.schemas import (
    BoundsOut,
    GoalNodeOut,
    GraphSummaryOut,
    Origin,
    SiteDetail,
    SiteOut,
    SpawnOut,
)
from app.site_graphs import SiteGraph
from sim.site import SiteError

router = APIRouter(prefix="/sites", tags=["sites"])


@router.get("", response_model=list[SiteOut])
def list_sites(graphs: GraphsDep) -> list[SiteOut]:
    """Every site under the maps folder."""
    out = []
    for name in graphs.site_names():
        try:
            out.append(SiteOut(name=name, description=graphs.site(name).description))
        except SiteError as err:
            out.append(SiteOut(name=name, description=f"(invalid: {err})"))
    return out


@router.get("/{site}", response_model=SiteDetail, responses=SITE | INVALID)
def get_site(site: SiteDep, graphs: GraphsDep) -> SiteDetail:
    """A site: origin, bounds, spawn and a summary of its graph."""
    try:
        summary, error = graph_summary(graphs.get(site.name)), None
    except GraphError as err:
        summary, error = None, str(err)
    return SiteDetail(name=site.name, description=site.description,
                      origin=Origin(lat=site.origin.lat, lon=site.origin.lon,
                                    alt=site.origin.alt),
                      bounds=BoundsOut(**site.bounds.__dict__),
                      spawn=SpawnOut(**site.spawn.__dict__), graph=summary, graph_error=error)


def graph_summary(sg: SiteGraph) -> GraphSummaryOut:
    goals = []
    for node_id, name in sg.graph.goals().items():
        node = sg.graph.nodes[node_id]
        lat, lon = sg.site.origin.to_geo(node.x, node.y)
        goals.append(GoalNodeOut(id=node_id, name=name, x=node.x, y=node.y, lat=lat, lon=lon))
    return GraphSummaryOut(nodes=len(sg.graph.nodes), edges=len(sg.graph.edges),
                           version=sg.version, warnings=len(sg.problems),
                           closed_edges=sorted(sg.router.closed_edges), goals=goals)
