"""Goals to routes: a goal given as a node id, a goal name, a map point or a lat/lon becomes a
graph node (points snap to the nearest node), and a list of goals becomes one route through
them."""

import difflib
from dataclasses import asdict, dataclass

from app.autonomy.routing import NoRoute, Route, Router
from app.site_graphs import SiteGraph


class GoalError(ValueError):
    """A goal that cannot be used: unknown node, too far from the graph, unreachable."""


class GoalNotFound(GoalError):
    """A goal naming a node id or a goal name that the site's graph does not have."""


@dataclass(frozen=True)
class ResolvedGoal:
    node: int
    x: float
    y: float
    snap_m: float
    """Distance from the requested point to the node it snapped to (0 for node goals)."""
    name: str | None
    """The goal node's name (None for an unnamed node)."""
    requested: dict
    """The goal as given: {"node": id}, {"name": text}, {"x": m, "y": m} or
    {"lat": deg, "lon": deg}."""

    def to_dict(self) -> dict:
        return asdict(self)


def resolve_goal(sg: SiteGraph, goal: dict, max_snap_m: float) -> ResolvedGoal:
    """The graph node a goal means."""
    router, graph = sg.router, sg.graph
    if "node" in goal:
        node_id = goal["node"]
        if node_id not in graph.nodes:
            raise GoalNotFound(f"site {sg.site.name!r} has no node {node_id}")
        snap = 0.0
    elif "name" in goal:
        node_id, snap = goal_by_name(sg, goal["name"]), 0.0
    else:
        if "lat" in goal:
            x, y = sg.site.origin.to_map(goal["lat"], goal["lon"])
        else:
            x, y = goal["x"], goal["y"]
        if not graph.nodes:
            raise GoalError(f"site {sg.site.name!r} has an empty graph")
        node_id, snap = router.nearest_node(x, y)
        if snap > max_snap_m:
            raise GoalError(f"goal ({x:.1f}, {y:.1f}) is {snap:.1f} m from the nearest node "
                            f"{node_id} (limit {max_snap_m:g} m)")
    node = graph.nodes[node_id]
    name = node.name if node.goal_name is not None else None
    return ResolvedGoal(node_id, node.x, node.y, round(snap, 3), name, dict(goal))


def goal_by_name(sg: SiteGraph, name: str) -> int:
    """The node of the site's goal with this name (exactly, else ignoring case and spacing);
    an unknown or shared name is a GoalError that lists the names it may have meant."""
    named = {n.id: n.name for n in sg.graph.nodes.values()
             if n.goal_name is not None and n.name is not None}
    for same in (lambda a: a, _folded):
        found = sorted(i for i, other in named.items() if same(other) == same(name))
        if len(found) == 1:
            return found[0]
        if found:
            raise GoalError(f"{len(found)} goals of site {sg.site.name!r} are named {name!r} "
                            f"(nodes {', '.join(map(str, found))}): give the node id")
    if not named:
        raise GoalNotFound(f"site {sg.site.name!r} has no named goals; give a node id or a "
                           "point")
    by_folded = {_folded(other): other for other in named.values()}
    close = [by_folded[k] for k in difflib.get_close_matches(_folded(name), by_folded, n=5,
                                                             cutoff=0.5)]
    if close:
        hint = "did you mean " + ", ".join(repr(c) for c in close) + "?"
    else:
        shown = sorted(set(named.values()))
        more = f" (and {len(shown) - 10} more)" if len(shown) > 10 else ""
        hint = "its goals are " + ", ".join(repr(c) for c in shown[:10]) + more
    raise GoalNotFound(f"site {sg.site.name!r} has no goal named {name!r}; {hint}")


def _folded(name: str) -> str:
    return " ".join(name.split()).casefold()


def plan(sg: SiteGraph, stops: list[ResolvedGoal], method: str = "astar") -> Route:
    """One route through the stops in order; raises GoalError naming the leg that fails."""
    route = sg.router.route_through([stops[0].node])
    for i, (a, b) in enumerate(zip(stops, stops[1:], strict=False)):
        try:
            route = route.then(sg.router.shortest_path(a.node, b.node, method))
        except NoRoute:
            raise GoalError(f"stop {i + 1} (node {b.node}) cannot be reached from stop {i} "
                            f"(node {a.node})") from None
    return route


def avoided_for_llc(sg: SiteGraph, stops: list[ResolvedGoal], route: Route) -> list[dict]:
    """The edges beyond the LLC's limits that the route would have taken without them (what the
    capability-aware route avoids), with the reason for each."""
    if not sg.beyond_llc:
        return []
    free = Router(sg.graph)
    for edge_id in sg.router.closed_edges - sg.beyond_llc.keys():
        free.close_edge(edge_id)
    try:
        unrestricted = free.route_through([s.node for s in stops])
    except NoRoute:
        return []
    if unrestricted.edges == route.edges:
        return []
    return [{"edge": e, "reason": sg.beyond_llc[e]} for e in unrestricted.edges
            if e in sg.beyond_llc]


def start_goal(sg: SiteGraph) -> dict:
    """Where missions start: the site's spawn point."""
    return {"x": sg.site.spawn.x, "y": sg.site.spawn.y}


def route_summary(route: Route, speed_mps: float) -> dict:
    return {"nodes": list(route.nodes), "edges": list(route.edges),
            "points": [list(p) for p in route.points], "length_m": round(route.length_m, 3),
            "cost": round(route.cost, 3), "eta_s": round(route.eta_s(speed_mps), 1)}
