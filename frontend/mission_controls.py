"""Mission controls of the 3D view: the goals clicked, Start, Pause, Resume, Cancel.

Goals clicked gather in a draft, planned by the service as a mission would be (snapped to
nodes, routed from the spawn) but stored nowhere, so that the robot does not set off after the
first click. **Start** hands the draft to `MissionService.create`: the mission is queued and the
service's worker runs it (at once when the robot is free). Pause, Resume and Cancel act on the
active mission (the one the robot runs, else the one started here while it is queued) through
`MissionService`, whose refusals (`InvalidTransition`) the view shows. The panel shows the
active mission's state (refreshed by the view about once a second) and the draft beside it.
"""

import math
from dataclasses import dataclass

from app.mission_states import ACTIVE, FINAL, MissionState
from app.services import Services
from app.store import Mission
from frontend.panels import Panels
from frontend.scene import DashboardScene


class ControlError(RuntimeError):
    """A control the current state does not allow (shown as a notification)."""


@dataclass(frozen=True)
class GoalsDraft:
    """Goals clicked and not started yet: as requested, resolved to nodes, and planned."""

    requested: tuple[dict, ...]
    goals: list[dict]
    plan: dict


class MissionControls:
    def __init__(self, services: Services, site_name: str, panels: Panels,
                 scene: DashboardScene):
        self.services, self.site_name = services, site_name
        self.panels, self.scene = panels, scene
        self.draft: GoalsDraft | None = None
        self.mission_id: int | None = None
        """The mission last started here."""
        self._shown: tuple | None = None
        self._drawn: tuple | None = None

    # --- goals ----------------------------------------------------------------------------------

    def add_goal(self, x: float, y: float) -> GoalsDraft:
        """A goal at a map point, appended to the draft (raises GoalError when the service
        cannot plan it: the draft stays as it was)."""
        requested = (*(self.draft.requested if self.draft else ()),
                     {"x": round(x, 3), "y": round(y, 3)})
        goals, plan = self.services.missions.preview(self.site_name, list(requested))
        self.draft = GoalsDraft(requested, goals, plan)
        self.show()
        return self.draft

    def clear(self) -> None:
        """Forget the goals clicked."""
        self.draft = None
        self.show()

    # --- the mission ----------------------------------------------------------------------------

    def start(self) -> Mission:
        """Queue the draft as a mission (the worker starts it when the robot is free)."""
        if self.draft is None:
            raise ControlError("click on the ground to add goals first")
        mission = self.services.missions.create(self.site_name, list(self.draft.requested))
        self.draft, self.mission_id = None, mission.id
        self.show()
        return mission

    def pause(self) -> Mission:
        return self._act(self.services.missions.pause, "pause")

    def resume(self) -> Mission:
        return self._act(self.services.missions.resume, "resume")

    def cancel(self) -> Mission:
        return self._act(self.services.missions.cancel, "cancel")

    def _act(self, action, verb: str) -> Mission:
        mission = self.active()
        if mission is None:
            raise ControlError(f"no mission to {verb}")
        mission = action(mission.id)
        self.show()
        return mission

    def active(self) -> Mission | None:
        """The mission the robot runs, else the one started here while queued or active."""
        worker = self.services.missions.worker
        running = worker.current if worker is not None else None
        for mission_id in (running, self.mission_id):
            if mission_id is None:
                continue
            mission = self.services.store.get_mission(mission_id)
            if mission is not None and (mission.state in ACTIVE or
                                        mission.state == MissionState.QUEUED):
                return mission
        return None

    def shown(self) -> Mission | None:
        """What the panel reports: the active mission, else the one last started here."""
        active = self.active()
        if active is not None or self.mission_id is None:
            return active
        return self.services.store.get_mission(self.mission_id)

    # --- the panel ------------------------------------------------------------------------------

    def show(self, force: bool = False) -> None:
        """The panel and the buttons, and the planned route and goals in the scene (each
        redrawn only when what it shows changed, unless `force`)."""
        mission = self.shown()
        state = mission.state if mission is not None else None
        text_key = (mission.id, state, len(mission.goals)) if mission else None, id(self.draft)
        if text_key != self._shown or force:
            self._shown = text_key
            self._show_text(mission)
        scene_key = (mission.id if mission else None, len(mission.goals) if mission else 0,
                     id(self.draft))
        if scene_key != self._drawn or force:
            self._drawn = scene_key
            self._show_plan(self.draft or mission)

    def _show_text(self, mission: Mission | None) -> None:
        parts = [mission_markdown(mission, self._review_url(mission))] \
            if mission is not None else []
        if self.draft is not None:
            parts.append(draft_markdown(self.draft))
        if not parts:
            parts.append("No mission yet: click on the ground to add goals, then **Start "
                         "mission**.")
        p = self.panels
        p.mission.content = "\n\n".join(parts)
        state = mission.state if mission is not None else None
        p.start_mission.disabled = self.draft is None
        p.pause_mission.disabled = state != MissionState.RUNNING
        p.resume_mission.disabled = state != MissionState.PAUSED
        p.cancel_mission.disabled = state is None or state in FINAL or \
            state == MissionState.INTERRUPTED
        p.new_mission.disabled = self.draft is None

    def _review_url(self, mission: Mission) -> str:
        """The service's review page of a mission (where `citynav serve` puts the service)."""
        settings = self.services.settings
        return f"http://{settings.host}:{settings.port}/missions/{mission.id}/review"

    def _show_plan(self, plan_of: GoalsDraft | Mission | None) -> None:
        """The draft's route and goals, else the mission's."""
        if plan_of is None:
            self.scene.show_route([])
            self.scene.show_goals([])
            return
        self.scene.show_route([tuple(q) for q in plan_of.plan.get("points", [])])
        self.scene.show_goals([(g["x"], g["y"], goal_label(g)) for g in plan_of.goals])


def mission_markdown(mission: Mission, review_url: str | None = None) -> str:
    lines = [f"**Mission {mission.id}** ({mission.state.value}), {len(mission.goals)} goal(s):"]
    lines += [f"{k + 1}. {goal_label(g)}" for k, g in enumerate(mission.goals)]
    plan = mission.plan
    lines.append(f"\nRoute {plan.get('length_m', 0):.0f} m, ETA "
                 f"{duration(plan.get('eta_s', 0))}")
    reason = mission.summary.get("reason")
    if mission.state in FINAL and reason:
        lines.append(f"  \n{mission.state.value.capitalize()}: {reason}")
    if mission.state in FINAL and review_url:
        lines.append(f"  \n[Review the mission]({review_url})")
    return "\n".join(lines)


def draft_markdown(draft: GoalsDraft) -> str:
    lines = [f"**New mission** (not started), {len(draft.goals)} goal(s):"]
    lines += [f"{k + 1}. {goal_label(g)}" for k, g in enumerate(draft.goals)]
    lines.append(f"\nRoute {draft.plan.get('length_m', 0):.0f} m, ETA "
                 f"{duration(draft.plan.get('eta_s', 0))}")
    return "\n".join(lines)


def goal_label(goal: dict) -> str:
    """A resolved goal as it reads in the panel and the scene: "Bakery (node 65)", "node 65"."""
    node, name = goal["node"], goal.get("name")
    return f"{name} (node {node})" if name and name != f"node {node}" else f"node {node}"


def duration(seconds: float) -> str:
    minutes, secs = divmod(int(math.ceil(seconds)), 60)
    return f"{minutes} min {secs:02d} s" if minutes else f"{secs} s"
