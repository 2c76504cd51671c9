"""Missions as the service creates them: goals resolved to nodes, planned, stored as queued.

The closed-loop runner (a later part) takes queued missions from the store and moves them
through the state machine; this module only creates, extends and cancels them.
"""

import math

from app.mission_states import MissionState
from app.planning import GoalError, plan, resolve_goal, route_summary, start_goal
from app.settings import Settings
from app.site_graphs import SiteGraphs
from app.store import Mission, Store


class MissionNotFound(LookupError):
    pass


class MissionService:
    def __init__(self, store: Store, graphs: SiteGraphs, settings: Settings):
        self.store = store
        self.graphs = graphs
        self.settings = settings

    def create(self, site: str, goals: list[dict]) -> Mission:
        """Resolve and plan the goals (raises GoalError), then store the mission as queued."""
        resolved, route_plan = self._plan(site, goals)
        return self.store.create_mission(site, resolved, route_plan)

    def add_goals(self, mission_id: int, goals: list[dict]) -> Mission:
        """Append goals to a queued mission (raises InvalidTransition once it has started)."""
        mission = self.get(mission_id)
        requested = [g["requested"] for g in mission.goals] + goals
        if len(requested) > self.settings.max_goals:
            raise GoalError(f"a mission takes at most {self.settings.max_goals} goals")
        resolved, route_plan = self._plan(mission.site, requested)
        return self.store.update_goals(mission_id, resolved, route_plan)

    def cancel(self, mission_id: int) -> Mission:
        self.get(mission_id)
        return self.store.set_state(mission_id, MissionState.CANCELLED, "cancelled by user")

    def get(self, mission_id: int) -> Mission:
        mission = self.store.get_mission(mission_id)
        if mission is None:
            raise MissionNotFound(f"no mission {mission_id}")
        return mission

    def _plan(self, site: str, goals: list[dict]) -> tuple[list[dict], dict]:
        sg = self.graphs.get(site)
        stops = [resolve_goal(sg, g, self.settings.max_snap_m) for g in goals]
        start = resolve_goal(sg, start_goal(sg), math.inf)
        route = plan(sg, [start, *stops])
        summary = route_summary(route, self.settings.nominal_speed_mps)
        summary.update(start_node=start.node, graph_version=sg.version)
        return [s.to_dict() for s in stops], summary
