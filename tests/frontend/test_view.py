"""The 3D view's actions without a browser: goals clicked become a mission on Start, authoring
goes through the service (validated, versioned), the token is asked for when the service is
exposed."""

import json
from pathlib import Path

import pytest

from app.services import Services
from app.site_graphs import GraphRejected
from app.store import InvalidTransition
from frontend.mission_controls import ControlError
from frontend.view import DashboardView, ViewError
from tests.navsite import free_port, service_settings


@pytest.fixture
def services(tmp_path):
    services = Services.create(service_settings(tmp_path))
    yield services
    services.close()


@pytest.fixture
def view(services):
    view = DashboardView(services, "test", port=free_port())
    yield view
    view.stop()


def graph_on_disk(services: Services) -> dict:
    return json.loads((services.settings.maps / "test" / "graph.geojson").read_text())


def test_clicked_goals_become_one_mission_on_start(view, services):
    # A ray from above, aimed at (9.5, 9.0) on the ground: snaps to node 3 (10, 10).
    view._on_click(type("Click", (), {"ray_origin": (9.5, -21.0, 40.0),
                                      "ray_direction": (0.0, 0.6, -0.8)})())
    draft = view.add_goal(0.5, 10.0)  # next to node 4: the goals clicked grow
    assert services.store.list_missions()[1] == 0  # nothing queued before Start
    assert [g["node"] for g in draft.goals] == [3, 4] and draft.plan["nodes"] == [1, 2, 3, 4]
    assert "not started" in view.panels.mission.content
    assert not view.panels.start_mission.disabled and view.panels.pause_mission.disabled
    mission = view.start_mission()
    missions, count = services.store.list_missions()
    assert count == 1 and missions[0].id == mission.id == view.mission_id
    goal = mission.goals[0]
    assert goal["node"] == 3 and goal["requested"] == pytest.approx({"x": 9.5, "y": 9.0})
    assert [g["node"] for g in mission.goals] == [3, 4] and mission.state == "queued"
    assert f"Mission {mission.id}** (queued)" in view.panels.mission.content
    assert view.panels.start_mission.disabled and not view.panels.cancel_mission.disabled
    view.add_goal(10.0, 0.0)  # the next mission's goals
    view.new_mission()  # forgotten
    with pytest.raises(ControlError, match="add goals first"):
        view.start_mission()
    assert services.store.list_missions()[1] == 1


def test_pause_and_resume_need_a_running_mission(view, services):
    """This service runs no missions: the mission stays queued and the service refuses."""
    view.add_goal(10.0, 0.0)
    view.start_mission()
    with pytest.raises(InvalidTransition):
        view.pause_mission()
    view._guard(view.resume_mission)  # a refusal is a notification, not a traceback
    mission = view.cancel_mission()
    assert mission.state == "cancelled"
    assert f"/missions/{mission.id}/review)" in view.panels.mission.content
    assert view.panels.cancel_mission.disabled
    with pytest.raises(ControlError, match="no mission to pause"):
        view.pause_mission()


def test_goal_far_from_the_graph_is_refused(view, services):
    view._guard(view.add_goal, -19.0, 29.0)  # 26.2 m from node 4: beyond max_snap_m (25)
    assert view.controls.draft is None
    view._guard(view.start_mission)
    assert services.store.list_missions()[1] == 0


def test_goals_after_a_start_make_another_mission(view, services):
    view.add_goal(10.0, 0.0)
    first = view.start_mission()
    view.cancel_mission()
    view.add_goal(0.0, 11.0)
    second = view.start_mission()
    assert second.id != first.id and [g["node"] for g in second.goals] == [4]
    assert services.store.get_mission(first.id).state == "cancelled"


def test_authoring_adds_nodes_and_edges_and_saves(view, services):
    before = graph_on_disk(services)
    view.set_mode("Author graph")
    a = view.add_node(5.0, -5.0)
    view.select(2)  # selection is now [a, 2]
    assert view.selected == [a, 2]
    edges = view.connect(both_ways=True)
    view.set_edges_between(speed_limit=0.5, cost=0.0)
    view.set_goal_name("Kiosk")  # names node 2
    assert view.dirty and a in view.draft.nodes
    assert graph_on_disk(services) == before  # the edits live in the draft until saved
    assert a not in {f["properties"]["id"] for f in graph_on_disk(services)["features"]}
    problems = view.save()
    assert graph_on_disk(services) != before
    saved = {f["properties"]["id"]: f["properties"] for f in graph_on_disk(services)["features"]}
    assert a in saved and all(e in saved for e in edges)
    assert saved[edges[0]]["metadata"] == {"speed_limit": 0.5}
    assert saved[2]["metadata"] == {"name": "Kiosk", "goal": True}
    assert not [p for p in problems if p.severity == "error"]
    assert "Saved as version" in view.panels.problems.content
    assert not view.dirty


def test_rejected_save_shows_problems_and_changes_nothing(view, services):
    before = graph_on_disk(services)
    view.set_mode("Author graph")
    view.draft.edges[0].properties["endid"] = 4242  # what a buggy edit could leave behind
    with pytest.raises(GraphRejected):
        view.save()
    assert "dangling-edge" not in view.panels.problems.content  # messages, not codes
    assert "4242" in view.panels.problems.content
    assert graph_on_disk(services) == before


def test_restore_previous_version_and_delete(view, services):
    original = graph_on_disk(services)
    view.set_mode("Author graph")
    view.select(1)
    view.select(2)
    assert view.delete_edges_between() == 2
    view.delete_selected_node()  # node 2 and its remaining edges
    view.save()
    assert 2 not in {f["properties"]["id"] for f in graph_on_disk(services)["features"]}
    view.restore_previous()
    assert graph_on_disk(services) == original
    assert 2 in view.draft.nodes


def test_author_clicks_select_nodes_or_add_them(view):
    view.set_mode("Author graph")
    # Straight down onto node 4 (0, 11): selects it; onto open ground: adds a node there.
    view.author_ray((0.0, 11.0, 30.0), (0.0, 0.0, -1.0))
    assert view.selected == [4]
    view.author_ray((-10.0, 5.0, 30.0), (0.0, 0.0, -1.0))
    new = view.selected[-1]
    assert view.draft.nodes[new].x == -10.0 and view.selected == [4, new]
    view.move_node(new, -9.0, 6.0)
    assert (view.draft.nodes[new].x, view.draft.nodes[new].y) == (-9.0, 6.0)


def test_changes_need_the_token_when_exposed(tmp_path):
    services = Services.create(service_settings(tmp_path, host="0.0.0.0", token="s3cret"))
    view = DashboardView(services, "test", host="127.0.0.1", port=free_port())
    try:
        with pytest.raises(ViewError, match="token"):
            view.add_goal(10.0, 0.0)
        view.local_token = "s3cret"
        assert view.add_goal(10.0, 0.0).goals[0]["node"] == 2
        view.local_token = ""
        with pytest.raises(ViewError, match="token"):
            view.start_mission()
    finally:
        view.stop()
        services.close()


def test_rest_edits_show_up_in_the_view(view, services):
    services.graphs.edit("test", lambda g: g.add_node(-5.0, -5.0), "test")
    assert len(view.scene._node_ids) == 6
    assert "6 nodes" in view.panels.site.content


def test_view_builds_on_the_default_site(tmp_path):
    """The real twin: static geometry merged by colour, the robot at the spawn, the graph."""
    from app.settings import Settings

    repo_maps = Path(__file__).resolve().parents[2] / "maps"
    if not (repo_maps / "default" / "graph.geojson").is_file():
        pytest.skip("the default site is not generated yet")
    services = Services.create(Settings(maps=repo_maps, data_dir=tmp_path, run_missions=False,
                                         _env_file=None))
    view = DashboardView(services, "default", port=free_port(), environment_map=False)
    try:
        graph = services.graphs.get("default").graph
        assert 3 <= len(view.scene.twin) <= 40  # merged by colour, not one mesh per geom
        assert len(view.scene.caster.tris) > 1000
        assert len(view.scene._node_ids) == len(graph.nodes)
        base = next(f for f in view.scene.bodies.values() if f.name == "/robot/base")
        spawn = services.graphs.site("default").spawn
        assert base.position[:2] == pytest.approx([spawn.x, spawn.y], abs=0.05)
        assert 0.3 < base.position[2] < 1.0
    finally:
        view.stop()
        services.close()


def test_dragging_the_gizmo_moves_the_selected_node(view):
    view.set_mode("Author graph")
    view.select(3)
    assert view.gizmo is not None
    view.gizmo.position = (12.0, 9.0, 0.4)
    view._dragged("update")
    view._dragged("end")
    node = view.draft.nodes[3]
    assert (node.x, node.y) == (12.0, 9.0) and view.dirty
    edge = view.draft.edges_with_id(102)[0]  # 2 -> 3 follows its end node
    assert edge.feature["geometry"]["coordinates"][0][-1] == [12.0, 9.0]


def test_goal_labels_read_well(view, services):
    view.add_goal(10.0, 0.5)  # node 2, unnamed
    view.add_goal(9.5, 9.5)   # node 3, "Cafe Corner"
    lines = view.panels.mission.content.splitlines()
    assert "1. node 2" in lines and "2. Cafe Corner (node 3)" in lines
    assert "node 2 (node 2)" not in view.panels.mission.content
    services.graphs.edit("test", lambda g: g.update_node_metadata(4, {"goal": True}), "test")
    mission = view.add_goal(0.0, 10.5)  # node 4: a goal without a name
    assert mission.goals[-1]["name"] is None
    assert view.panels.mission.content.splitlines()[-3] == "3. node 4"


class FakeClient:
    """What the view uses of a connected browser (its id, scene and panel)."""

    def __init__(self, view, client_id):
        self.client_id = client_id
        self.scene = view.server.scene
        self.gui = view.server.gui


def test_each_browser_has_its_own_selection(view, services):
    a, b = FakeClient(view, 7), FakeClient(view, 8)
    view._connected(a)
    view._connected(b)
    view.set_mode("Author graph")
    view.select(1, who=7)
    view.select(2, who=7)
    view.select(3, who=8)
    assert (view.selection(7), view.selection(8), view.selected) == ([1, 2], [3], [])
    text = {who: view._selections[who].text.content for who in (7, 8)}
    assert text[7].startswith("Selected nodes: 1, 2 (a one-way edge goes from the first")
    assert text[8] == "Selected nodes: 3 (click another to make a pair)"
    [edge] = view.connect(both_ways=False, who=7)
    assert (view.draft.edges_with_id(edge)[0].start, view.draft.edges_with_id(edge)[0].end) == (
        1, 2)
    with pytest.raises(ViewError, match="select two nodes"):
        view.connect(both_ways=False, who=8)  # b's one node is not a's pair
    view.set_goal_name("Kiosk", who=8)
    assert view.draft.nodes[3].name == "Kiosk" and view.draft.nodes[2].name is None
    new = view.add_node(-10.0, 5.0, who=8)
    assert view.selection(8) == [3, new] and view.selection(7) == [1, 2]
    view.delete_selected_node(who=7)  # a's last: node 2
    assert 2 not in view.draft.nodes and view.selection(7) == [1]
    view._disconnected(a)
    with pytest.raises(ViewError, match="no longer connected"):
        view.select(1, who=7)
    assert view.selection(8) == [3, new]


def test_a_goal_name_is_bounded_in_the_view(view):
    view.set_mode("Author graph")
    view.select(3)
    with pytest.raises(ViewError, match="at most 200 characters"):
        view.set_goal_name("x" * 201)
    view.set_goal_name("y" * 200)
    assert view.draft.nodes[3].name == "y" * 200


def test_each_browser_types_its_own_token(tmp_path):
    """Exposed: the token field is each browser's own, so no browser sees another's token."""
    services = Services.create(service_settings(tmp_path, host="0.0.0.0", token="s3cret"))
    view = DashboardView(services, "test", host="127.0.0.1", port=free_port())
    try:
        a, b = FakeClient(view, 7), FakeClient(view, 8)
        view._connected(a)
        view._connected(b)
        assert view._tokens[7] is not view._tokens[8]
        view._tokens[7].value = "s3cret"
        assert view.add_goal(10.0, 0.0, who=7).goals[0]["node"] == 2
        assert view._tokens[8].value == ""
        with pytest.raises(ViewError, match="token"):
            view.add_goal(0.0, 11.0, who=8)
        with pytest.raises(ViewError, match="token"):
            view.add_goal(0.0, 11.0)  # the local token is not set either
    finally:
        view.stop()
        services.close()
