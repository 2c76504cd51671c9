"""The dashboard's 3D view: goal clicking, mission controls, the live mission and graph
authoring on one site.

The view holds no mission or graph logic of its own: goals and the mission controls go through
`MissionService` (frontend/mission_controls.py: the goals clicked are a draft until **Start**
queues them), graph changes through `SiteGraphs` (validated, atomic, versioned). Authoring
edits a draft copy of the graph; **Save** hands the draft to the service, which refuses it with
the problems listed when it has errors. While a mission runs, the view's `LivePublisher` (in
the worker's publishers) draws it at 10 Hz from a thread of its own (frontend/live.py,
frontend/live_scene.py) and tells its events as notifications.

Every action is a method taking map coordinates or ids (`add_goal`, `author_click`, `connect`,
`save`, ...), so that tests drive the same code as clicks in the browser. The draft and the mode
are shared by every browser; each browser has its own selection (frontend/selection.py), named
by its viser client id in `who` (LOCAL, for calls made without a browser, has its own too).
"""

import logging
import secrets
import threading
import time

import viser

from app.autonomy.graph import MAX_NAME, GraphProblem, NavGraph
from app.autonomy.mission_runner import MissionEvent, MissionResult
from app.planning import GoalError
from app.services import Services
from app.site_graphs import GraphRejected
from app.store import InvalidTransition, Mission
from frontend.live import History, LivePublisher, LiveSample
from frontend.live_scene import LiveScene
from frontend.mission_controls import ControlError, GoalsDraft, MissionControls
from frontend.panels import HELP, MODES, build_panels
from frontend.scene import DashboardScene
from frontend.selection import Selection
from sim.world import World

log = logging.getLogger("citynav.view")
LOCAL = None
"""`who` for calls made without a browser."""
IDLE_S = 1.0  # s between refreshes of the mission panel (its state changes in the worker)
NOTIFIED = {  # mission events told as notifications: title, colour
    "start": ("Mission started", "blue"),
    "replan": ("Re-plan", "yellow"),
    "localization_degenerate": ("Localization degraded", "orange"),
    "localization_lost": ("Localization lost", "red"),
    "localization_recovered": ("Localization recovered", "green"),
    "goal_reached": ("Goal reached", "green"),
}
ENDED = {"succeeded": ("Mission succeeded", "green"), "failed": ("Mission failed", "red"),
         "cancelled": ("Mission cancelled", "gray")}


class ViewError(RuntimeError):
    """An action the view refuses (shown to the user as a notification)."""


class DashboardView:
    def __init__(self, services: Services, site_name: str, host: str = "127.0.0.1",
                 port: int = 8080, server: viser.ViserServer | None = None,
                 environment_map: bool = True):
        self.services = services
        self.site = services.graphs.site(site_name)
        self.server = server or viser.ViserServer(host=host, port=port, verbose=False)
        world = World(self.site, lidars=())  # the robot standing at the spawn, people placed
        self.scene = DashboardScene(self.server, world.model, world.data,
                                    environment_map=environment_map)
        self.panels = build_panels(self.server)
        self.controls = MissionControls(services, self.site.name, self.panels, self.scene)
        self.live = LiveScene(self.server, self.scene)
        self.publisher = LivePublisher(self, [f.name.rsplit("/", 1)[1]
                                              for f in self.scene.bodies.values()])
        self._tokens: dict[int, viser.GuiTextHandle] = {}
        self.local_token = ""
        """The token for calls made without a browser (when the service is exposed)."""
        self._lock = threading.RLock()
        self._last_idle = 0.0
        self._live_mission: int | None = None
        self.mode = MODES[0]
        self.draft: NavGraph | None = None
        self.dirty = False
        self._selections: dict[int | None, Selection] = {
            LOCAL: Selection(self.server.scene, None, prefix="/author/local")}
        self._set_camera()
        self._wire()
        self.server.on_client_connect(self._connected)
        self.server.on_client_disconnect(self._disconnected)
        services.graphs.subscribe(self._graph_changed)
        self.refresh()
        if services.missions.worker is not None:  # every mission the service runs, live
            services.missions.worker.publishers.append(self.publisher)
        self.publisher.start()

    @property
    def url(self) -> str:
        return f"http://{self.server.get_host()}:{self.server.get_port()}/"

    @property
    def mission_id(self) -> int | None:
        """The mission last started here."""
        return self.controls.mission_id

    def stop(self) -> None:
        worker = self.services.missions.worker
        if worker is not None and self.publisher in worker.publishers:
            worker.publishers.remove(self.publisher)
        self.publisher.stop()
        self.server.stop()

    @property
    def selected(self) -> list[int]:
        """The local selection (calls made without a browser)."""
        return self._selections[LOCAL].nodes

    @property
    def gizmo(self) -> viser.TransformControlsHandle | None:
        """The local selection's drag gizmo."""
        return self._selections[LOCAL].gizmo

    def selection(self, who: int | None = LOCAL) -> list[int]:
        """The nodes a browser (viser client id) has selected, in order."""
        return list(self._selection(who).nodes)

    def _selection(self, who: int | None) -> Selection:
        try:
            return self._selections[who]
        except KeyError:
            raise ViewError("this browser is no longer connected; reload the page") from None

    def _connected(self, client: viser.ClientHandle) -> None:
        """A browser's own token field (when the service is exposed: a shared field would show
        one browser's token to all) and selection line (inside the shared authoring folder)."""
        with self._lock:
            if self.services.settings.requires_token:
                self._tokens[client.client_id] = client.gui.add_text(
                    "Token", "", hint="The service token (needed for changes here).",
                    order=self.panels.help.order + 0.5)
            with self.panels.author_folder:
                text = client.gui.add_markdown("", order=self.panels.selection.order + 0.5)
            self._selections[client.client_id] = Selection(
                client.scene, text, prefix=f"/author/{client.client_id}")
            self._show_selection(client.client_id)

    def _disconnected(self, client: viser.ClientHandle) -> None:
        with self._lock:
            self._selections.pop(client.client_id, None)
            self._tokens.pop(client.client_id, None)

    # --- wiring ---------------------------------------------------------------------------------

    def _wire(self) -> None:
        p = self.panels
        self.server.scene.on_click()(self._on_click)
        p.mode.on_update(lambda event: self._guard(self.set_mode, p.mode.value,
                                                   who=event.client_id))
        actions = [(p.new_mission, lambda who: self.new_mission()),
                   (p.start_mission, lambda who: self.start_mission(who)),
                   (p.pause_mission, lambda who: self.pause_mission(who)),
                   (p.resume_mission, lambda who: self.resume_mission(who)),
                   (p.cancel_mission, lambda who: self.cancel_mission(who)),
                   (p.connect_one_way, lambda who: self.connect(both_ways=False, who=who)),
                   (p.connect_both, lambda who: self.connect(both_ways=True, who=who)),
                   (p.delete_node, lambda who: self.delete_selected_node(who=who)),
                   (p.delete_edges, lambda who: self.delete_edges_between(who=who)),
                   (p.apply_edge, lambda who: self.set_edges_between(
                       speed_limit=float(p.speed_limit.value), cost=float(p.cost.value),
                       who=who)),
                   (p.close_edges, lambda who: self.close_edges_between(True, who=who)),
                   (p.reopen_edges, lambda who: self.close_edges_between(False, who=who)),
                   (p.apply_name, lambda who: self.set_goal_name(p.goal_name.value, who=who)),
                   (p.save, lambda who: self.save(who)),
                   (p.discard, lambda who: self.discard()),
                   (p.restore, lambda who: self.restore_previous(who))]
        for button, action in actions:
            button.on_click(lambda event, act=action: self._guard(act, event.client_id,
                                                                  who=event.client_id))

    def _guard(self, action, *args, who: int | None = LOCAL):
        """Run a user action; refusals become notifications (to the browser that acted)
        instead of tracebacks."""
        try:
            with self._lock:
                return action(*args)
        except (ViewError, ControlError, GoalError, InvalidTransition, GraphRejected,
                KeyError) as err:
            message = str(err.args[0]) if isinstance(err, KeyError) and err.args else str(err)
            self._notify("Not done", message, "red", who)
        return None

    def _on_click(self, event: viser.SceneClickEvent) -> None:
        who = getattr(event, "client_id", LOCAL)
        if self.mode == MODES[0]:
            hit = self.scene.pick(event.ray_origin, event.ray_direction)
            if hit is not None:
                self._guard(self.add_goal, float(hit[0]), float(hit[1]), who, who=who)
        else:
            self._guard(lambda: self.author_ray(event.ray_origin, event.ray_direction, who=who),
                        who=who)

    def _authorize(self, who: int | None = LOCAL) -> None:
        """Changes need the service token when it is exposed: the one `who` typed in."""
        settings = self.services.settings
        if not settings.requires_token:
            return
        field = self._tokens.get(who) if who is not LOCAL else None
        given = self.local_token if who is LOCAL else (field.value if field else "")
        expected = settings.token.get_secret_value() if settings.token else ""
        if not given or not secrets.compare_digest(given.encode(), expected.encode()):
            raise ViewError("enter the service token in the panel to make changes")

    # --- modes ----------------------------------------------------------------------------------

    def set_mode(self, mode: str) -> None:
        if mode not in MODES:
            raise ViewError(f"unknown mode {mode!r}")
        self.mode = mode
        self.panels.help.content = HELP[mode]
        authoring = mode == MODES[1]
        self.panels.goals_folder.visible = not authoring
        self.panels.author_folder.visible = authoring
        if authoring and self.draft is None:
            self.draft = self.services.graphs.get(self.site.name).graph.copy()
            self.dirty = False
        for selection in self._selections.values():
            selection.clear()
        self.refresh()

    # --- goals and the mission -----------------------------------------------------------------

    def add_goal(self, x: float, y: float, who: int | None = LOCAL) -> GoalsDraft:
        """A goal at a map point, added to the goals clicked (planned, not started)."""
        self._authorize(who)
        return self.controls.add_goal(x, y)

    def new_mission(self) -> None:
        """Forget the goals clicked."""
        self.controls.clear()

    def start_mission(self, who: int | None = LOCAL) -> Mission:
        """Queue the goals clicked as a mission: the service's worker runs it."""
        self._authorize(who)
        return self.controls.start()

    def pause_mission(self, who: int | None = LOCAL) -> Mission:
        self._authorize(who)
        return self.controls.pause()

    def resume_mission(self, who: int | None = LOCAL) -> Mission:
        self._authorize(who)
        return self.controls.resume()

    def cancel_mission(self, who: int | None = LOCAL) -> Mission:
        self._authorize(who)
        return self.controls.cancel()

    # --- the live mission (the publisher's thread; frontend/live.py) ---------------------------

    def show(self, sample: LiveSample, history: History) -> None:
        self.live.draw(sample, history, self._live_title())

    def _live_title(self) -> str:
        """"Mission 3": the one the worker runs (or ran last: its end is told after it)."""
        worker = self.services.missions.worker
        current = worker.current if worker is not None else None
        if current is not None:
            self._live_mission = current
        return f"Mission {self._live_mission}" if self._live_mission is not None else "Mission"

    def announce(self, item: MissionEvent | MissionResult) -> None:
        """Mission events as notifications to every browser; the end also clears the live
        layers and updates the panel."""
        if isinstance(item, MissionResult):
            self.live.ended(self._live_title(), item.state, item.reason)
            title, colour = ENDED.get(item.state, ("Mission ended", "gray"))
            self._notify(title, item.reason, colour,
                         auto_close_seconds=None if item.state == "failed" else 8.0)
            with self._lock:
                self.controls.show()
        elif item.kind in NOTIFIED:
            title, colour = NOTIFIED[item.kind]
            self._notify(title, f"t = {item.t:.1f} s: {item.message}", colour)

    def idle(self) -> None:
        """About once a second: the mission panel follows the state (set by the worker or the
        API) without a click."""
        now = time.monotonic()
        if now - self._last_idle < IDLE_S:
            return
        self._last_idle = now
        if self.mode == MODES[0]:
            with self._lock:
                self.controls.show()

    # --- authoring ------------------------------------------------------------------------------

    def _need_draft(self) -> NavGraph:
        if self.draft is None:
            raise ViewError("switch to 'Author graph' first")
        return self.draft

    def author_ray(self, origin, direction, who: int | None = LOCAL) -> None:
        """A click while authoring: on a node selects it, elsewhere adds a node there."""
        draft = self._need_draft()
        node = self.scene.nearest_node_on_ray(draft, origin, direction)
        if node is not None:
            self.select(node, who=who)
            return
        hit = self.scene.pick(origin, direction)
        if hit is not None:
            self.add_node(float(hit[0]), float(hit[1]), who=who)

    def add_node(self, x: float, y: float, who: int | None = LOCAL) -> int:
        """A node at a map point, selected by `who`."""
        node = self._need_draft().add_node(round(x, 3), round(y, 3))
        self._selection(who).pick(node.id)
        self._changed()
        return node.id

    def select(self, node_id: int, who: int | None = LOCAL) -> None:
        if node_id not in self._need_draft().nodes:
            raise ViewError(f"no node {node_id}")
        self._selection(who).pick(node_id)
        self._show_selection(who)

    def move_node(self, node_id: int, x: float, y: float) -> None:
        self._need_draft().move_node(node_id, x, y)
        self._changed()

    def connect(self, both_ways: bool, who: int | None = LOCAL) -> list[int]:
        a, b = self._pair(who)
        draft = self._need_draft()
        ids = [draft.add_edge(a, b).id]
        if both_ways:
            ids.append(draft.add_edge(b, a).id)
        self._changed()
        return ids

    def delete_selected_node(self, who: int | None = LOCAL) -> None:
        selection = self._selection(who)
        if not selection.nodes:
            raise ViewError("select a node first")
        self._need_draft().delete_node(selection.nodes.pop())
        self._changed()

    def delete_edges_between(self, who: int | None = LOCAL) -> int:
        a, b = self._pair(who)
        draft = self._need_draft()
        edges = draft.edges_between(a, b)
        if not edges:
            raise ViewError(f"no edge between nodes {a} and {b}")
        for edge_id in {e.id for e in edges}:
            draft.delete_edge(edge_id)
        self._changed()
        return len(edges)

    def set_edges_between(self, speed_limit: float, cost: float,
                          who: int | None = LOCAL) -> None:
        """Speed limit on the edges between the selection; cost > 0 fixes their cost."""
        a, b = self._pair(who)
        draft = self._need_draft()
        edges = draft.edges_between(a, b)
        if not edges:
            raise ViewError(f"no edge between nodes {a} and {b}")
        for edge in edges:
            props = edge.properties
            draft.update_edge(edge.id, metadata={"speed_limit": None if speed_limit >= 1 else
                                                 round(speed_limit, 3)})
            if cost > 0:
                props.update(cost=float(cost), overridable=False)
            else:
                props.pop("cost", None)
                props.pop("overridable", None)
        self._changed()

    def close_edges_between(self, closed: bool, who: int | None = LOCAL) -> None:
        """Run-time closure of the saved edges between the selection (not a draft change)."""
        self._authorize(who)
        a, b = self._pair(who)
        saved = self.services.graphs.get(self.site.name)
        edges = saved.graph.edges_between(a, b)
        if not edges:
            raise ViewError(f"no saved edge between nodes {a} and {b}")
        for edge_id in {e.id for e in edges}:
            self.services.graphs.set_closed(self.site.name, edge_id, closed)

    def set_goal_name(self, name: str, who: int | None = LOCAL) -> None:
        """Name the last selected node as a goal (an empty name removes it)."""
        selection = self._selection(who)
        if not selection.nodes:
            raise ViewError("select a node first")
        name = name.strip()
        if len(name) > MAX_NAME:
            raise ViewError(f"a goal name has at most {MAX_NAME} characters ({len(name)} given)")
        self._need_draft().update_node_metadata(
            selection.nodes[-1], {"name": name or None, "goal": True if name else None})
        self._changed()

    def save(self, who: int | None = LOCAL) -> list[GraphProblem]:
        """Hand the draft to the service; errors refuse it (shown), warnings are listed."""
        self._authorize(who)
        draft = self._need_draft()
        try:
            saved = self.services.graphs.replace(self.site.name, draft.doc,
                                                 reason="authored in the 3D view")
        except GraphRejected as err:
            self.panels.problems.content = _problems_markdown(err.problems, "Not saved")
            raise
        self.draft = saved.graph.copy()
        self.dirty = False
        self.panels.problems.content = _problems_markdown(
            saved.problems, f"Saved as version {saved.version}")
        self.refresh()
        return saved.problems

    def discard(self) -> None:
        self.draft = self.services.graphs.get(self.site.name).graph.copy()
        self.dirty = False
        for selection in self._selections.values():
            selection.clear()
        self.panels.problems.content = "Draft discarded."
        self.refresh()

    def restore_previous(self, who: int | None = LOCAL) -> int:
        """Restore the version saved before the current one; returns the version restored."""
        self._authorize(who)
        graphs = self.services.graphs
        current = graphs.get(self.site.name).version
        older = [v.version for v in graphs.versions(self.site.name)
                 if current is None or v.version < current]
        if not older:
            raise ViewError("there is no earlier version")
        saved = graphs.restore(self.site.name, older[0])
        self.draft = saved.graph.copy() if self.draft is not None else None
        self.dirty = False
        self.panels.problems.content = f"Restored version {older[0]} (now version " \
                                       f"{saved.version})."
        self.refresh()
        return older[0]

    def _pair(self, who: int | None) -> tuple[int, int]:
        nodes = self._selection(who).nodes
        if len(nodes) != 2:
            raise ViewError("select two nodes (click one, then the other)")
        return nodes[0], nodes[1]

    def _changed(self) -> None:
        self.dirty = True
        self.refresh()

    # --- drawing --------------------------------------------------------------------------------

    def refresh(self) -> None:
        """Redraw the graph (the draft while authoring), the panels and every selection."""
        saved = self.services.graphs.get(self.site.name)
        authoring = self.mode == MODES[1] and self.draft is not None
        graph = self.draft if authoring else saved.graph
        self.scene.show_graph(graph, saved.router.closed_edges)
        self.panels.site.content = (
            f"**{self.site.name}**: {self.site.description}  \n{len(saved.graph.nodes)} nodes, "
            f"{len(saved.graph.edges)} edges, version {saved.version or '-'}")
        if authoring:
            state = "unsaved changes" if self.dirty else "no changes"
            self.panels.selection.content = f"Draft of the graph ({state})"
        for who in list(self._selections):
            self._show_selection(who)
        if not authoring:
            self.controls.show(force=True)

    def _show_selection(self, who: int | None) -> None:
        selection = self._selections.get(who)
        if selection is None:
            return
        authoring = self.mode == MODES[1] and self.draft is not None
        selection.show(self.scene, self.draft if authoring else None,
                       lambda phase: self._guard(self._dragged, phase, who, who=who))

    def _dragged(self, phase: str, who: int | None = LOCAL) -> None:
        """A gizmo moves its browser's last selected node: the node's sphere and the markers
        follow, its edges on release."""
        selection = self._selections.get(who)
        if self.draft is None or selection is None or not selection.nodes or (
                selection.gizmo is None):
            return
        x, y = (float(c) for c in selection.gizmo.position[:2])
        node_id = selection.nodes[-1]
        self.draft.move_node(node_id, round(x, 3), round(y, 3))
        self.dirty = True
        if phase == "end":
            self.refresh()
        else:
            self.scene.move_node_marker(self.draft, node_id)
            selection.draw_markers(self.scene, self.draft)

    def _graph_changed(self, site_name: str) -> None:
        """The saved graph changed (here, or through the REST API)."""
        if site_name != self.site.name:
            return
        with self._lock:
            if self.draft is not None and not self.dirty:
                self.draft = self.services.graphs.get(site_name).graph.copy()
            self.refresh()

    def _set_camera(self) -> None:
        b = self.site.bounds
        cx, cy = (b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2
        span = max(b.x_max - b.x_min, b.y_max - b.y_min)
        z = self.scene.ground_z(cx, cy)
        self.scene.set_camera((cx, cy, z), (cx, cy - 0.45 * span, z + 0.6 * span))

    def _notify(self, title: str, body: str, color: str, who: int | None = LOCAL,
                auto_close_seconds: float | None = 6.0) -> None:
        """To the browser `who` (to every browser for LOCAL); None: stays until closed."""
        log.info("%s: %s", title, body)
        clients = self.server.get_clients()
        for client_id, client in clients.items():
            if who is LOCAL or client_id == who:
                client.add_notification(title, body, color=color,
                                        auto_close_seconds=auto_close_seconds)


def _problems_markdown(problems: list[GraphProblem], title: str) -> str:
    if not problems:
        return f"**{title}**: no problems."
    rows = [f"- {p.severity}: {p.message}" + (f" (id {p.feature_id})"
                                              if p.feature_id is not None else "")
            for p in problems[:30]]
    more = f"\n- ... and {len(problems) - 30} more" if len(problems) > 30 else ""
    return f"**{title}**:\n" + "\n".join(rows) + more

