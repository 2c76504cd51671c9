"""Routes: plan between nodes, map points or lat/lon on a site's graph."""

import math

from fastapi import APIRouter

from app.api.responses import GOALS
from app.deps import SettingsDep, SiteGraphDep
from app.planning import avoided_for_llc, plan, resolve_goal, route_summary, start_goal
from app.schemas import ResolvedGoalOut, RouteOut, RouteRequest

router = APIRouter(prefix="/sites/{site}/routes", tags=["routes"], responses=GOALS)


@router.post("", response_model=RouteOut)
def plan_route(sg: SiteGraphDep, settings: SettingsDep, body: RouteRequest) -> RouteOut:
    """The cheapest route from `start` (default: the spawn) through `via` to `goal`.

    Points snap to the nearest node (up to `max_snap_m` for goals); an unreachable goal is 422.
    Edges beyond what the committed LLC can do (stairs, steps, slopes) are closed; `avoided`
    lists those the route would have taken otherwise.
    """
    if body.start is None:
        start = resolve_goal(sg, start_goal(sg), math.inf)
    else:
        start = resolve_goal(sg, body.start.model_dump(), settings.max_snap_m)
    stops = [resolve_goal(sg, g.model_dump(), settings.max_snap_m)
             for g in [*body.via, body.goal]]
    route = plan(sg, [start, *stops], body.method)
    summary = route_summary(route, settings.nominal_speed_mps)
    return RouteOut(start=ResolvedGoalOut(**start.to_dict()),
                    goal=ResolvedGoalOut(**stops[-1].to_dict()),
                    avoided=avoided_for_llc(sg, [start, *stops], route), **summary)
