"""Missions as the service creates them: goals resolved to nodes, planned, stored as queued.

The closed-loop runner (a later part) takes queued missions from the store and moves them
through the state machine; this module only creates, extends and cancels them.
"""

import math

from app.mission_states import MissionState
from app.mission_worker import MissionWorker
from app.planning import (
    GoalError,
    avoided_for_llc,
    plan,
    resolve_goal,
    route_summary,
    start_goal,
)
from app.settings import Settings
from app.site_graphs import SiteGraphs
from app.store import InvalidTransition, Mission, Store


class MissionNotFound(LookupError):
    pass


class MissionService:
    def __init__(self, store: Store, graphs: SiteGraphs, settings: Settings,
                 worker: MissionWorker | None = None):
        self.store = store
        self.graphs = graphs
        self.settings = settings
        self.worker = worker
        """Runs the queued missions (None: they stay queued, e.g. a service that only plans)."""

    def create(self, site: str, goals: list[dict]) -> Mission:
        """Resolve and plan the goals (raises GoalError), then store the mission as queued."""
        resolved, route_plan = self._plan(site, goals)
        mission = self.store.create_mission(site, resolved, route_plan)
        if self.worker is not None:
            self.worker.notify()
        return mission

    def preview(self, site: str, goals: list[dict]) -> tuple[list[dict], dict]:
        """Resolve and plan goals as `create` would, storing nothing (raises GoalError): the
        3D view's goals before its Start."""
        if len(goals) > self.settings.max_goals:
            raise GoalError(f"a mission takes at most {self.settings.max_goals} goals")
        return self._plan(site, goals)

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
        if self.worker is not None:
            return self.worker.cancel(mission_id)
        return self.store.set_state(mission_id, MissionState.CANCELLED, "cancelled by user")

    def pause(self, mission_id: int) -> Mission:
        """Stop the robot where it is (raises InvalidTransition unless running)."""
        self.get(mission_id)
        if self.worker is None:
            raise InvalidTransition("this service runs no missions: nothing to pause")
        return self.worker.pause(mission_id)

    def resume(self, mission_id: int) -> Mission:
        self.get(mission_id)
        if self.worker is None:
            raise InvalidTransition("this service runs no missions: nothing to resume")
        return self.worker.resume(mission_id)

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
        summary.update(start_node=start.node, graph_version=sg.version,
                       avoided=avoided_for_llc(sg, [start, *stops], route))
        return [s.to_dict() for s in stops], summary
