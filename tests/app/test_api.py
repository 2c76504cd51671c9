"""The REST service through TestClient, on a tmp maps folder (see tests/navsite.py)."""

import json

import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError

from app.main import create_app
from app.mission_states import MissionState
from app.services import Services
from app.settings import Settings
from sim.site import load_site
from tests.navsite import SIDE_34, service_settings


@pytest.fixture
def settings(tmp_path) -> Settings:
    return service_settings(tmp_path)


@pytest.fixture
def client(settings):
    with TestClient(create_app(settings)) as c:
        yield c


def graph_file(settings: Settings, site: str = "test"):
    return settings.maps / site / "graph.geojson"


def test_sites_list_and_detail(client):
    assert [s["name"] for s in client.get("/api/sites").json()] == ["bare", "test"]
    detail = client.get("/api/sites/test").json()
    assert detail["bounds"] == {"x_min": -20.0, "x_max": 30.0, "y_min": -20.0, "y_max": 30.0}
    assert detail["origin"]["lat"] == 47.4125
    graph = detail["graph"]
    assert (graph["nodes"], graph["edges"]) == (5, 10)
    assert {g["name"] for g in graph["goals"]} == {"Cafe Corner", "Dead End"}
    cafe = next(g for g in graph["goals"] if g["id"] == 3)
    assert cafe["lat"] == pytest.approx(47.4125 + 10 / 6378137 * 180 / 3.141592653589793)
    assert client.get("/api/sites/bare").json()["graph"]["nodes"] == 0


@pytest.mark.parametrize("name", ["nowhere", "..", "a.b", "%2E%2E%2Fetc"])
def test_unknown_or_escaping_site_names_are_refused(client, name):
    answer = client.get(f"/api/sites/{name}/graph")
    assert answer.status_code in (404, 422)
    assert "detail" in answer.json()


def test_graph_is_served_as_saved(client, settings):
    answer = client.get("/api/sites/test/graph")
    assert answer.headers["content-type"].startswith("application/geo+json")
    assert answer.json() == json.loads(graph_file(settings).read_text())


def test_edits_are_saved_and_versioned(client, settings):
    original = json.loads(graph_file(settings).read_text())
    made = client.post("/api/sites/test/graph/nodes", json={"x": 5.0, "y": -4.0,
                                                            "metadata": {"name": "Kiosk"}})
    assert made.status_code == 201
    node = made.json()["node"]
    assert node["goal_name"] == "Kiosk"
    edges = client.post("/api/sites/test/graph/edges",
                        json={"startid": 2, "endid": node["id"], "both_ways": True,
                              "speed_limit": 0.5})
    assert edges.status_code == 201
    changed = edges.json()["changed"]
    assert [(e["startid"], e["endid"]) for e in changed] == [(2, node["id"]), (node["id"], 2)]
    assert changed[0]["cost"] == pytest.approx((5**2 + 4**2) ** 0.5 / 0.5)
    moved = client.patch(f"/api/sites/test/graph/nodes/{node['id']}", json={"x": 6.0, "y": -4.0})
    assert moved.json()["node"]["x"] == 6.0
    on_disk = json.loads(graph_file(settings).read_text())
    assert node["id"] in [f["properties"]["id"] for f in on_disk["features"]]
    versions = client.get("/api/sites/test/graph/versions").json()
    # version 1 is the file as it was before the first edit, then one per save
    assert [v["version"] for v in versions] == [4, 3, 2, 1]
    assert versions[-1]["reason"] == "on disk before the edit"
    assert client.get("/api/sites/test/graph/versions/1").json() == original
    restored = client.post("/api/sites/test/graph/versions/1/restore")
    assert restored.status_code == 200 and restored.json()["version"] == 5
    assert json.loads(graph_file(settings).read_text()) == original
    deleted = client.delete("/api/sites/test/graph/nodes/5").json()
    assert deleted["deleted_edges"] == [201]


def test_rejected_edits_leave_the_saved_file_unchanged(client, settings):
    before = graph_file(settings).read_bytes()
    bad = json.loads(before)
    bad["features"][-1]["properties"]["endid"] = 77           # dangling edge 201
    bad["features"][0]["geometry"]["coordinates"] = ["x", 0]  # node 1 without coordinates
    answer = client.put("/api/sites/test/graph", json=bad)
    assert answer.status_code == 422
    problems = {(p["code"], p["feature_id"]) for p in answer.json()["problems"]}
    assert {("dangling-edge", 201), ("invalid-coordinates", 1)} <= problems
    assert client.patch("/api/sites/test/graph/edges/100",
                        json={"metadata": {"speed_limit": "fast"}}).status_code == 422
    assert client.delete("/api/sites/test/graph/nodes/999").status_code == 404
    assert client.delete("/api/sites/test/graph/edges/999").status_code == 404
    assert client.post("/api/sites/test/graph/edges",
                       json={"startid": 1, "endid": 999}).status_code == 404
    assert client.post("/api/sites/test/graph/nodes", json={"x": "east"}).status_code == 422
    assert client.put("/api/sites/test/graph", content=b"{not json",
                      headers={"content-type": "application/json"}).status_code == 422
    assert graph_file(settings).read_bytes() == before
    assert client.get("/api/sites/test/graph/versions").json() == []


def test_validate_reports_without_saving(client, settings):
    doc = json.loads(graph_file(settings).read_text())
    doc["features"].append({"type": "Feature", "properties": {"id": 300, "startid": 3,
                                                              "endid": 3},
                            "geometry": {"type": "LineString", "coordinates": [[0, 0], [0, 0]]}})
    report = client.post("/api/sites/test/graph/validate", json=doc).json()
    assert report["valid"] and report["errors"] == 0
    assert ("self-loop", 300) in {(p["code"], p["feature_id"]) for p in report["problems"]}
    assert len(json.loads(graph_file(settings).read_text())["features"]) == 15


def test_first_save_creates_the_graph_file_of_a_bare_site(client, settings):
    assert not graph_file(settings, "bare").exists()
    a = client.post("/api/sites/bare/graph/nodes", json={"x": 0, "y": 0}).json()["node"]["id"]
    b = client.post("/api/sites/bare/graph/nodes", json={"x": 3, "y": 4}).json()["node"]["id"]
    client.post("/api/sites/bare/graph/edges", json={"startid": a, "endid": b})
    route = client.post("/api/sites/bare/routes", json={"start": {"node": a},
                                                        "goal": {"node": b}}).json()
    assert route["nodes"] == [a, b] and route["length_m"] == pytest.approx(5.0)
    assert json.loads(graph_file(settings, "bare").read_text())["name"] == "bare"


def test_routes_between_nodes_points_and_lat_lon(client, settings):
    by_node = client.post("/api/sites/test/routes",
                          json={"start": {"node": 1}, "goal": {"node": 3}}).json()
    assert by_node["nodes"] == [1, 2, 3] and by_node["length_m"] == pytest.approx(20.0)
    assert by_node["eta_s"] == pytest.approx(20.0 / settings.nominal_speed_mps, abs=0.1)
    lat, lon = load_site("test", settings.maps).origin.to_geo(0.3, 10.8)  # next to node 4
    by_point = client.post("/api/sites/test/routes",
                           json={"start": {"x": 9.0, "y": 9.2}, "goal": {"lat": lat, "lon": lon}})
    body = by_point.json()
    assert body["nodes"] == [3, 4] and body["length_m"] == pytest.approx(SIDE_34, abs=1e-3)
    assert body["start"]["snap_m"] == pytest.approx((1 + 0.8**2) ** 0.5, abs=1e-3)
    from_spawn = client.post("/api/sites/test/routes", json={"goal": {"node": 4}}).json()
    assert from_spawn["start"]["node"] == 1 and from_spawn["nodes"] == [1, 4]
    unreachable = client.post("/api/sites/test/routes",
                              json={"start": {"node": 5}, "goal": {"node": 1}})
    assert unreachable.status_code == 422 and "cannot be reached" in unreachable.json()["detail"]
    far = client.post("/api/sites/test/routes", json={"goal": {"x": 500.0, "y": 0.0}})
    assert far.status_code == 422 and "nearest node" in far.json()["detail"]
    assert client.post("/api/sites/test/graph/edges/100/close").json()[0]["closed"]
    detour = client.post("/api/sites/test/routes",
                         json={"start": {"node": 1}, "goal": {"node": 3}}).json()
    assert detour["nodes"] == [1, 4, 3]
    assert client.get("/api/sites/test").json()["graph"]["closed_edges"] == [100]
    client.post("/api/sites/test/graph/edges/100/reopen")
    assert client.post("/api/sites/test/routes", json={"start": {"node": 1},
                                                      "goal": {"node": 3}}).json()["nodes"] == [
        1, 2, 3]


def test_mission_lifecycle(client):
    made = client.post("/api/missions", json={"site": "test", "goals": [
        {"node": 3}, {"x": 0.4, "y": 10.5}]})
    assert made.status_code == 201
    mission = made.json()
    assert mission["state"] == "queued"
    assert [g["node"] for g in mission["goals"]] == [3, 4]
    assert mission["goals"][0]["name"] == "Cafe Corner"
    assert mission["plan"]["start_node"] == 1 and mission["plan"]["nodes"] == [1, 2, 3, 4]
    assert mission["plan"]["length_m"] == pytest.approx(20 + SIDE_34, abs=1e-3)
    extended = client.post(f"/api/missions/{mission['id']}/goals", json={"goals": [{"node": 1}]})
    assert extended.json()["plan"]["nodes"] == [1, 2, 3, 4, 1]
    listed = client.get("/api/missions", params={"state": "queued"}).json()
    assert listed["count"] == 1 and listed["data"][0]["id"] == mission["id"]
    cancelled = client.post(f"/api/missions/{mission['id']}/cancel").json()
    assert cancelled["state"] == "cancelled" and cancelled["finished_at"]
    again = client.post(f"/api/missions/{mission['id']}/cancel")
    assert again.status_code == 409 and "cancelled" in again.json()["detail"]
    late = client.post(f"/api/missions/{mission['id']}/goals", json={"goals": [{"node": 2}]})
    assert late.status_code == 409
    kinds = [e["kind"] for e in client.get(f"/api/missions/{mission['id']}/events").json()]
    assert kinds == ["created", "goals", "state"]


@pytest.mark.parametrize("body", [
    {"site": "test", "goals": []},
    {"site": "test", "goals": [{"node": 1, "x": 2}]},
    {"site": "test", "goals": [{"lat": 95, "lon": 0}]},
    {"site": "test", "goals": [{"x": 1e300, "y": 0}]},
    {"site": "../x", "goals": [{"node": 1}]},
    {"goals": [{"node": 1}]},
])
def test_malformed_mission_bodies_are_422(client, body):
    answer = client.post("/api/missions", json=body)
    assert answer.status_code == 422
    assert answer.json()["detail"]


def test_mission_errors_say_what_is_wrong(client):
    assert client.post("/api/missions", json={"site": "nowhere", "goals": [{"node": 1}]}
                       ).status_code == 404
    unknown_node = client.post("/api/missions", json={"site": "test", "goals": [{"node": 42}]})
    assert unknown_node.status_code == 404 and "no node 42" in unknown_node.json()["detail"]
    assert client.get("/api/missions/12345").status_code == 404
    assert client.get("/api/missions/99999999999999999999999").status_code == 422


def test_missions_survive_a_restart(settings):
    with TestClient(create_app(settings)) as client:
        mission_id = client.post("/api/missions", json={"site": "test", "goals": [
            {"node": 2}]}).json()["id"]
        running_id = client.post("/api/missions", json={"site": "test", "goals": [
            {"node": 3}]}).json()["id"]
        client.app.state.services.store.set_state(running_id, MissionState.RUNNING)
    with TestClient(create_app(settings)) as client:
        assert client.get(f"/api/missions/{mission_id}").json()["state"] == "queued"
        assert client.get(f"/api/missions/{running_id}").json()["state"] == "interrupted"


def test_token_guards_changes_when_exposed(tmp_path):
    with pytest.raises(ValidationError, match="CITYNAV_TOKEN"):
        service_settings(tmp_path, host="0.0.0.0")
    settings = service_settings(tmp_path, host="0.0.0.0", token="s3cret")
    with TestClient(create_app(settings)) as client:
        body = {"site": "test", "goals": [{"node": 2}]}
        assert client.get("/api/missions").status_code == 200
        refused = client.post("/api/missions", json=body)
        assert refused.status_code == 401 and "token" in refused.json()["detail"]
        wrong = client.post("/api/missions", json=body, headers={"Authorization": "Bearer no"})
        assert wrong.status_code == 401
        ok = client.post("/api/missions", json=body, headers={"Authorization": "Bearer s3cret"})
        assert ok.status_code == 201


def test_oversized_bodies_are_413(tmp_path):
    settings = service_settings(tmp_path, max_body_bytes=4096)
    with TestClient(create_app(settings)) as client:
        big = {"type": "FeatureCollection", "features": [], "pad": "x" * 5000}
        answer = client.put("/api/sites/test/graph", json=big)
        assert answer.status_code == 413 and "4096" in answer.json()["detail"]

        def chunks():  # no content-length: counted as it streams
            yield b'{"type": "FeatureCollection", "features": [], "pad": "'
            for _ in range(10):
                yield b"x" * 1000
            yield b'"}'

        streamed = client.put("/api/sites/test/graph", content=chunks(),
                              headers={"content-type": "application/json"})
        assert streamed.status_code == 413
        assert client.get("/api/sites/test/graph/versions").json() == []


def test_home_page_links_docs_and_viewer(client, settings):
    page = client.get("/").text
    assert 'href="/docs"' in page
    assert f":{settings.viewer_port}/" in page
    assert client.get("/docs").status_code == 200


def test_services_share_one_store(settings):
    services = Services.create(settings)
    try:
        with TestClient(create_app(services=services)) as client:
            client.post("/api/missions", json={"site": "test", "goals": [{"node": 2}]})
        assert services.store.list_missions()[1] == 1  # still open after the app stopped
    finally:
        services.close()


# --- bad input ------------------------------------------------------------------------------

def concrete_paths(client) -> list[tuple[str, str]]:
    """Every (method, path) of the spec that takes a body, with real ids filled in."""
    mission = client.post("/api/missions", json={"site": "test", "goals": [{"node": 2}]}).json()
    client.post("/api/sites/test/graph/nodes", json={"x": 1.0, "y": 1.0})  # makes version 1
    values = {"site": "test", "node_id": "1", "edge_id": "100", "version": "1",
              "mission_id": str(mission["id"])}
    found = []
    for template, operations in client.app.openapi()["paths"].items():
        path = template.format(**values)
        found += [(m.upper(), path) for m, op in operations.items() if "requestBody" in op]
    return found


@pytest.mark.parametrize("number", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_in_any_body_are_422(client, settings, number):
    before = graph_file(settings).read_bytes()
    paths = concrete_paths(client)
    assert len(paths) >= 9  # PUT graph, validate, nodes, edges, routes, missions, goals, ...
    for method, path in paths:
        for body in (f'{{"x": {number}, "y": 0}}',
                     f'{{"site": "test", "goals": [{{"x": {number}, "y": 0}}]}}',
                     f'{{"type": "FeatureCollection", "features": [], "pad": [{number}]}}'):
            answer = client.request(method, path, content=body,
                                    headers={"content-type": "application/json"})
            assert answer.status_code == 422, (method, path, body, answer.text)
            assert number.lstrip("-") in answer.json()["detail"][0]["msg"]
    assert graph_file(settings).read_bytes() != before  # the node added above, nothing else
    assert b"NaN" not in graph_file(settings).read_bytes()
    assert b"Infinity" not in graph_file(settings).read_bytes()


def test_a_body_that_is_not_text_is_422(client):
    answer = client.post("/api/missions", content=b'{"site": "\xff\xc0"}',
                         headers={"content-type": "application/json"})
    assert answer.status_code == 422 and "UTF-8" in answer.json()["detail"][0]["msg"]


def test_validation_answers_carry_odd_inputs(client):
    """A 422 echoes the input it refused: JSON-safe, and a huge text cut short."""
    huge = "x" * 1_000_000
    answer = client.post("/api/sites/test/graph/nodes", json={"x": 1, "y": 2,
                                                              "metadata": {"name": huge}})
    assert answer.status_code == 422
    assert len(answer.content) < 5000
    assert "1000000 characters" in answer.text


@pytest.mark.parametrize("doc", [
    {"type": "FeatureCollection", "features": []},
    {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"id": 1}, "geometry": {"type": "Point",
                                                                  "coordinates": [0, 0]}}]},
])
def test_a_graph_without_nodes_or_edges_is_refused(client, settings, doc):
    before = graph_file(settings).read_bytes()
    answer = client.put("/api/sites/test/graph", json=doc)
    assert answer.status_code == 422
    codes = {p["code"] for p in answer.json()["problems"] if p["severity"] == "error"}
    assert codes == ({"no-nodes", "no-edges"} if not doc["features"] else {"no-edges"})
    assert graph_file(settings).read_bytes() == before
    report = client.post("/api/sites/test/graph/validate", json=doc).json()
    assert not report["valid"] and {p["code"] for p in report["problems"]} >= codes


def test_an_edit_may_not_take_the_last_edge_away(client, settings):
    edges = [e["id"] for e in client.get("/api/sites/test/graph/edges").json()]
    for edge_id in edges[:-1]:
        assert client.delete(f"/api/sites/test/graph/edges/{edge_id}").status_code == 200
    kept = graph_file(settings).read_bytes()
    last = client.delete(f"/api/sites/test/graph/edges/{edges[-1]}")
    assert last.status_code == 409
    assert "without nodes or edges" in last.json()["detail"]
    assert graph_file(settings).read_bytes() == kept


@pytest.mark.parametrize(("metadata", "ok"), [
    ({"name": "n" * 200}, True),
    ({"name": "n" * 201}, False),
    ({"name": ""}, False),
    ({"name": 42}, False),
    ({"description": "d" * 2000}, True),
    ({"description": "d" * 2001}, False),
    ({"notes": [[[[[[[[[["deep"]]]]]]]]]]}, False),
    ({"k" * 101: 1}, False),
])
def test_names_and_texts_are_bounded(client, settings, metadata, ok):
    answer = client.post("/api/sites/test/graph/nodes", json={"x": 1, "y": 2,
                                                              "metadata": metadata})
    assert answer.status_code == (201 if ok else 422), answer.text
    saved = json.loads(graph_file(settings).read_text())
    assert any(f["properties"].get("metadata") == metadata for f in saved["features"]) == ok


def test_a_graph_document_with_an_overlong_goal_name_is_refused(client, settings):
    doc = json.loads(graph_file(settings).read_text())
    doc["features"][0]["properties"]["metadata"] = {"name": "B" * 5000}
    answer = client.put("/api/sites/test/graph", json=doc)
    assert answer.status_code == 422
    assert [p["code"] for p in answer.json()["problems"] if p["severity"] == "error"] == [
        "invalid-name"]


def test_goals_by_name(client):
    made = client.post("/api/missions", json={"site": "test", "goals": [
        {"name": "Cafe Corner"}, {"name": "  dead   END "}]})
    assert made.status_code == 201, made.text
    goals = made.json()["goals"]
    assert [(g["node"], g["name"]) for g in goals] == [(3, "Cafe Corner"), (5, "Dead End")]
    assert goals[0]["requested"] == {"name": "Cafe Corner"}
    route = client.post("/api/sites/test/routes", json={"start": {"node": 1},
                                                        "goal": {"name": "cafe corner"}})
    assert route.json()["nodes"] == [1, 2, 3]
    typo = client.post("/api/missions", json={"site": "test", "goals": [{"name": "Cafe Cornr"}]})
    assert typo.status_code == 404
    assert typo.json()["detail"] == ("site 'test' has no goal named 'Cafe Cornr'; did you mean "
                                     "'Cafe Corner'?")
    unknown = client.post("/api/missions", json={"site": "test", "goals": [{"name": "Zoo"}]})
    assert unknown.status_code == 404
    assert "its goals are 'Cafe Corner', 'Dead End'" in unknown.json()["detail"]
    too_long = client.post("/api/missions", json={"site": "test", "goals": [{"name": "x" * 201}]})
    assert too_long.status_code == 422


def test_a_name_shared_by_two_goals_asks_for_the_node(client):
    client.patch("/api/sites/test/graph/nodes/4", json={"metadata": {"name": "Cafe Corner"}})
    answer = client.post("/api/missions", json={"site": "test", "goals": [
        {"name": "Cafe Corner"}]})
    assert answer.status_code == 422
    assert "(nodes 3, 4): give the node id" in answer.json()["detail"]


def test_a_saved_graph_keeps_its_file_mode(client, settings):
    path = graph_file(settings)
    path.chmod(0o644)
    assert client.post("/api/sites/test/graph/nodes", json={"x": 1, "y": 1}).status_code == 201
    assert path.stat().st_mode & 0o777 == 0o644
    path.chmod(0o640)
    assert client.post("/api/sites/test/graph/nodes", json={"x": 2, "y": 1}).status_code == 201
    assert path.stat().st_mode & 0o777 == 0o640


def test_spec_declares_the_token_only_where_it_is_needed(tmp_path, settings):
    local = create_app(settings).openapi()
    assert "securitySchemes" not in local.get("components", {})
    assert not [op for ops in local["paths"].values() for op in ops.values()
                if "security" in op or "401" in op["responses"]]
    exposed = create_app(service_settings(tmp_path, host="0.0.0.0", token="s3cret")).openapi()
    assert exposed["components"]["securitySchemes"]["bearerToken"]["scheme"] == "bearer"
    for path, operations in exposed["paths"].items():
        for method, op in operations.items():
            guarded = method != "get"
            assert ("security" in op) == guarded and ("401" in op["responses"]) == guarded, (
                method, path)


def test_spec_documents_the_error_answers(client):
    spec = client.app.openapi()
    paths = spec["paths"]
    ref = "#/components/schemas/"
    node = paths["/api/sites/{site}/graph/nodes/{node_id}"]
    for method in ("get", "patch", "delete"):
        answers = node[method]["responses"]
        assert {"404", "409", "422"} <= set(answers)
        assert answers["404"]["content"]["application/json"]["schema"] == {"$ref": ref +
                                                                          "ErrorOut"}
        assert answers["422"]["content"]["application/json"]["schema"] == {
            "$ref": ref + "UnprocessableOut"}
    assert "409" in paths["/api/missions/{mission_id}/cancel"]["post"]["responses"]
    assert "413" in paths["/api/sites/{site}/graph"]["put"]["responses"]
    assert "413" not in paths["/api/sites/{site}/graph"]["get"]["responses"]
    assert "HTTPValidationError" not in spec["components"]["schemas"]


def test_422_bodies_match_their_schema(client):
    from app.schemas import UnprocessableOut

    malformed = client.post("/api/missions", json={"site": "test", "goals": [{"x": "east"}]})
    refused = client.put("/api/sites/test/graph", json={"type": "FeatureCollection",
                                                         "features": [{"type": "Feature"}]})
    far = client.post("/api/sites/test/routes", json={"goal": {"x": 500.0, "y": 0.0}})
    for answer in (malformed, refused, far):
        assert answer.status_code == 422
        body = UnprocessableOut.model_validate(answer.json())
        assert body.detail
    assert isinstance(UnprocessableOut.model_validate(malformed.json()).detail, list)
    assert UnprocessableOut.model_validate(refused.json()).problems[0].code == "missing-id"


def test_validate_uses_its_site(client):
    doc = {"type": "FeatureCollection", "features": []}
    assert client.post("/api/sites/nowhere/graph/validate", json=doc).status_code == 404
    assert client.post("/api/sites/bare/graph/validate", json=doc).status_code == 200


def test_405_lists_every_method_of_the_path(client):
    answer = client.request("OPTIONS", "/api/sites/test/graph/nodes/1")
    assert answer.status_code == 405
    assert answer.headers["allow"] == "DELETE, GET, HEAD, PATCH"


@pytest.mark.parametrize("page", ["/docs", "/redoc"])
def test_docs_pages_use_the_service_assets_only(client, page):
    import re

    answer = client.get(page)
    assert answer.status_code == 200
    assert "default-src 'self'" in answer.headers["content-security-policy"]
    urls = re.findall(r'(?:src|href)="([^"]+)"', answer.text) + re.findall(
        r"""(?:url|spec-url)\s*[:=]\s*['"]([^'"]+)['"]""", answer.text)
    assert urls and all(u.startswith("/") for u in urls), urls
    for url in urls:
        assert client.get(url).status_code == 200, url


def test_ids_may_be_written_as_integral_numbers(client):
    """JSON has one number type: a node id of 3.0 is node 3 (JSON Schema agrees); 3.5 is no id."""
    made = client.post("/api/missions", json={"site": "test", "goals": [{"node": 3.0}]})
    assert made.status_code == 201 and made.json()["goals"][0]["node"] == 3
    assert client.post("/api/missions", json={"site": "test", "goals": [{"node": 3.5}]}
                       ).status_code == 422
    assert client.post("/api/missions", json={"site": "test", "goals": [{"node": True}]}
                       ).status_code == 422
    node = client.app.openapi()["components"]["schemas"]["NodeGoal"]["properties"]["node"]
    assert (node["type"], node["minimum"], node["maximum"]) == ("integer", 0, 2**53 - 1)
