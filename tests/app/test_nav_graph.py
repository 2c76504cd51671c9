"""The Nav2 GeoJSON graph: lossless round trips, every problem named, Nav2 edge costs, edits."""

import copy
import json
import math
import os
from pathlib import Path

import pytest

from app.autonomy.graph import (
    MAX_NAME,
    GraphError,
    dumps_graph,
    edge_cost,
    load_graph,
    read_graph,
    save_graph,
    validate_text,
    write_atomic,
)
from app.autonomy.routing import Router
from tests.navsite import SQUARE_NODES, edge_feature, node_feature, square_graph_doc

DEFAULT_GRAPH = Path(__file__).resolve().parents[2] / "maps" / "default" / "graph.geojson"


def rich_doc() -> dict:
    """A graph using every optional field and some fields no spec knows."""
    doc = square_graph_doc()
    doc["x-generator"] = {"tool": "qgis", "version": 3}
    doc["features"][0]["properties"]["operations"] = {
        "open_door": {"type": "open_door", "trigger": "ON_ENTER", "metadata": {"door": 4}}}
    doc["features"][1]["properties"]["colour"] = "red"
    doc["features"][1]["geometry"]["coordinates"] = [10.0, 0.0, 0.25]  # 3-D position kept
    doc["features"][1]["bbox"] = [10, 0, 10, 0]
    doc["features"][5]["properties"].update(cost=3.5, overridable=False,
                                            metadata={"surface": "cobbles", "penalty": 1})
    doc["features"][6]["geometry"] = {"type": "LineString", "coordinates": [[10, 0], [0, 0]]}
    doc["features"].append({"type": "Feature", "properties": {"id": 900, "kind": "zone"},
                            "geometry": {"type": "Polygon",
                                         "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}})
    return doc


def codes(problems) -> set[tuple[str, str, int | None]]:
    return {(p.severity, p.code, p.feature_id) for p in problems}


def test_round_trip_is_lossless():
    doc = rich_doc()
    graph, problems = read_graph(json.dumps(doc))
    assert json.loads(dumps_graph(graph)) == doc
    text = dumps_graph(graph)
    assert dumps_graph(read_graph(text)[0]) == text  # our own files come back byte for byte
    assert ("warning", "ignored-geometry", 900) in codes(problems)


def test_default_site_graph_loads_and_round_trips():
    if not DEFAULT_GRAPH.is_file():
        pytest.skip("maps/default/graph.geojson not generated yet")
    text = DEFAULT_GRAPH.read_text()
    graph, problems = read_graph(text)
    assert len(graph.nodes) > 10 and len(graph.edges) > 10
    assert graph.goals(), "the default site names its goals"
    assert not [p for p in problems if p.code == "unreachable-goal"]
    assert json.loads(dumps_graph(graph)) == json.loads(text)


def test_each_error_is_named_with_its_feature_id():
    nodes = dict(SQUARE_NODES)
    features = [node_feature(1, *nodes[1]), node_feature(2, *nodes[2]),
                node_feature(2, 5.0, 5.0),                                     # duplicate id
                {"type": "Feature", "properties": {"frame": "map"},             # no id
                 "geometry": {"type": "Point", "coordinates": [1, 1]}},
                {"type": "Feature", "properties": {"id": 7},                    # bad coordinates
                 "geometry": {"type": "Point", "coordinates": ["a", 1]}},
                {"type": "Feature", "properties": {"id": 8}, "geometry": None},  # no geometry
                edge_feature(300, 1, 99, nodes),                                # dangling endid
                edge_feature(301, 42, 2, nodes),                                # dangling startid
                edge_feature(302, 1, 2, nodes, cost=-1, overridable=False),     # negative cost
                edge_feature(303, 1, 2, nodes, metadata={"speed_limit": 0}),    # unusable limit
                {"type": "Feature", "properties": {"id": 304, "startid": 1},    # no endid
                 "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 0]]}},
                node_feature(306, 1.0, 2.0, name="x" * (MAX_NAME + 1))]         # name too long
    doc = {"type": "FeatureCollection", "features": features}
    problems = validate_text(json.dumps(doc))
    assert {("error", "duplicate-node-id", 2), ("error", "invalid-coordinates", 7),
            ("error", "invalid-coordinates", 8), ("error", "dangling-edge", 300),
            ("error", "dangling-edge", 301), ("error", "invalid-cost", 302),
            ("error", "invalid-speed-limit", 303), ("error", "missing-endid", 304),
            ("error", "invalid-name", 306)} <= codes(problems)
    missing_id = [p for p in problems if p.code == "missing-id"]
    assert [p.feature_index for p in missing_id] == [3]
    with pytest.raises(GraphError) as err:
        read_graph(json.dumps(doc))
    assert "duplicate-node-id" in str(err.value)


@pytest.mark.parametrize(("text", "code"), [
    ("{not json", "invalid-json"),
    ('{"type": "Feature"}', "not-a-feature-collection"),
    ('{"type": "FeatureCollection"}', "no-features"),
])
def test_document_level_errors(text, code):
    problems = validate_text(text)
    assert [(p.severity, p.code) for p in problems] == [("error", code)]


def test_warnings_load_the_graph_and_say_what_is_odd():
    doc = square_graph_doc()
    nodes = {**SQUARE_NODES, 6: (30.0, 30.0), 7: (-5.0, -5.0)}
    doc["features"] += [node_feature(6, *nodes[6], goal=True, name="Island"),
                        node_feature(7, *nodes[7]),
                        edge_feature(202, 7, 1, nodes),                  # 7 can leave, not return
                        edge_feature(202, 1, 4, nodes),                  # duplicate edge id
                        edge_feature(203, 2, 2, nodes)]                  # self-loop
    graph, problems = read_graph(json.dumps(doc))
    assert graph is not None and len(graph.nodes) == 7
    assert codes(problems) == {
        ("warning", "duplicate-edge-id", 202), ("warning", "self-loop", 203),
        ("warning", "disconnected-node", 5), ("warning", "unreachable-goal", 5),
        ("warning", "disconnected-node", 6), ("warning", "unreachable-goal", 6),
        ("warning", "disconnected-node", 7)}
    by_node = {p.feature_id: p.message for p in problems if p.code == "disconnected-node"}
    assert "dead end" in by_node[5]
    assert "no path in or out" in by_node[6]
    assert "cannot be reached" in by_node[7]


def test_edge_cost_follows_nav2_defaults():
    graph, _ = read_graph(json.dumps(square_graph_doc()))
    edge_12 = graph.edges_with_id(100)[0]
    assert graph.cost(edge_12) == pytest.approx(10.0)
    assert graph.cost(graph.edges_with_id(200)[0]) == pytest.approx(math.hypot(10, 10) / 0.5)
    props = edge_12.properties
    props["cost"] = 3.0                                  # overridable (default): scorer wins
    assert graph.cost(edge_12) == pytest.approx(10.0)
    props["overridable"] = False                         # fixed cost replaces the scorer
    assert graph.cost(edge_12) == pytest.approx(3.0)
    props.pop("cost")
    props["metadata"] = {"speed_limit": 0.25, "penalty": 2.5}
    assert edge_cost(edge_12, graph.nodes[1], graph.nodes[2]) == pytest.approx(10 / 0.25 + 2.5)


def test_edits_keep_document_and_indexes_in_step():
    graph, _ = read_graph(json.dumps(square_graph_doc()))
    node = graph.add_node(5.0, -3.0, metadata={"name": "Kiosk"})
    assert node.id == 202  # one past the largest id in use (edge 201)
    edge = graph.add_edge(2, node.id)
    assert edge.feature["geometry"]["type"] == "MultiLineString"  # like the file's edges
    graph.move_node(2, 12.0, 1.0)
    assert graph.edges_with_id(100)[0].feature["geometry"]["coordinates"] == [[[0.0, 0.0],
                                                                              [12.0, 1.0]]]
    assert edge.feature["geometry"]["coordinates"][0][0] == [12.0, 1.0]
    removed = graph.delete_node(5)
    assert removed == [201]
    assert graph.delete_edge(102) == 1
    reread, _ = read_graph(dumps_graph(graph))
    assert set(reread.nodes) == {1, 2, 3, 4, 202}
    assert {e.id for e in reread.edges} == {e.id for e in graph.edges}
    assert 102 not in {e.id for e in reread.edges}
    assert reread.nodes[2].x == 12.0 and reread.nodes[202].goal_name == "Kiosk"


def test_rejected_save_leaves_the_file_unchanged(tmp_path):
    path = tmp_path / "graph.geojson"
    graph, _ = read_graph(json.dumps(square_graph_doc()))
    save_graph(graph, path)
    before = path.read_bytes()
    broken = graph.copy()
    broken.edges[0].properties["endid"] = 999
    with pytest.raises(GraphError) as err:
        save_graph(broken, path)
    assert ("error", "dangling-edge", 100) in codes(err.value.problems)
    assert path.read_bytes() == before
    assert load_graph(path).nodes.keys() == graph.nodes.keys()


def test_atomic_write_keeps_the_old_file_when_interrupted(tmp_path, monkeypatch):
    path = tmp_path / "graph.geojson"
    path.write_text("old")

    def crash(*_args):
        raise OSError("disk gone")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError):
        write_atomic(path, "new")
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["graph.geojson"]


def test_copy_is_independent():
    graph, _ = read_graph(json.dumps(square_graph_doc()))
    before = copy.deepcopy(graph.doc)
    other = graph.copy()
    other.move_node(1, 50.0, 50.0)
    other.delete_edge(100)
    assert graph.doc == before


def nav2_accepted_doc() -> dict:
    """A graph Nav2's GeoJSON loader accepts (it reads edges from startid/endid only) with the
    edge geometries and shapes it never looks at broken in every way."""
    doc = square_graph_doc()
    by_id = {f["properties"]["id"]: f for f in doc["features"]}
    by_id[100]["geometry"] = {"type": "LineString"}                              # none at all
    by_id[101]["geometry"]["coordinates"] = [[[10.0, 0.0]]]                      # one point
    by_id[102]["geometry"] = {"type": "LineString", "coordinates": "10,0 10,10"}  # a text
    by_id[103]["geometry"]["coordinates"] = [[10.0, 10.0], [10.0, None]]         # flat + null
    by_id[104]["properties"]["operations"] = [{"type": "open_door", "trigger": "ON_ENTER"}]
    by_id[105]["properties"]["metadata"] = "cobbles"                             # not an object
    by_id[106]["properties"].update(cost=-3.0)                                   # unused cost
    doc["features"].append({"type": "Feature", "properties": {"kind": "zone"},   # no id
                            "geometry": {"type": "Polygon",
                                         "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}})
    return doc


def test_a_graph_nav2_accepts_loads_with_warnings():
    doc = nav2_accepted_doc()
    graph, problems = read_graph(json.dumps(doc))
    assert not [p for p in problems if p.severity == "error"]
    assert {("warning", "edge-geometry", i) for i in (100, 101, 102, 103)} <= codes(problems)
    assert ("warning", "metadata-not-object", 105) in codes(problems)
    assert ("warning", "ignored-cost", 106) in codes(problems)
    assert [p.feature_index for p in problems if p.code == "ignored-geometry"] == [15]
    assert len(graph.edges) == 10
    # Geometry taken from the nodes where it is malformed, the edge's own line elsewhere.
    broken = graph.edges_with_id(100)[0]
    assert not broken.geometry_ok and graph.polyline(broken) == [(0.0, 0.0), (10.0, 0.0)]
    good = graph.edges_with_id(200)[0]
    assert good.geometry_ok and graph.polyline(good) == [(0.0, 0.0), (10.0, 10.0)]
    assert graph.cost(broken) == pytest.approx(10.0)
    assert graph.cost(graph.edges_with_id(106)[0]) == pytest.approx(11.0)  # 4 -> 1, cost unused
    assert graph.edges_with_id(105)[0].metadata == {}
    # Routing runs over the malformed edges: 1 -> 2 is edge 100, 2 -> 3 edge 102.
    route = Router(graph).shortest_path(1, 3, "dijkstra")
    assert list(route.nodes) == [1, 2, 3] and list(route.edges) == [100, 102]
    assert route.length_m == pytest.approx(20.0)


def test_malformed_edge_geometry_is_kept_for_the_round_trip(tmp_path):
    doc = nav2_accepted_doc()
    graph, _ = read_graph(json.dumps(doc))
    graph.move_node(2, 11.0, 1.0)  # the well-formed lines follow, the malformed stay as given
    by_id = {f["properties"].get("id"): f for f in graph.features}
    assert by_id[100]["geometry"] == {"type": "LineString"}
    assert by_id[102]["geometry"]["coordinates"] == "10,0 10,10"
    assert by_id[201]["geometry"]["coordinates"] == [[[11.0, 1.0], [20.0, 0.0]]]
    graph.move_node(2, 10.0, 0.0)
    save_graph(graph, tmp_path / "graph.geojson")
    assert json.loads((tmp_path / "graph.geojson").read_text()) == doc


def test_operations_must_be_an_object_or_a_list():
    doc = square_graph_doc()
    doc["features"][0]["properties"]["operations"] = "open the door"  # Nav2 refuses it too
    assert ("error", "invalid-operations", 1) in codes(validate_text(json.dumps(doc)))


def test_a_whole_graph_needs_nodes_and_edges():
    empty = {"type": "FeatureCollection", "features": []}
    assert codes(validate_text(json.dumps(empty))) == {("error", "no-nodes", None),
                                                       ("error", "no-edges", None)}
    one_node = {"type": "FeatureCollection", "features": [node_feature(1, 0.0, 0.0)]}
    assert codes(validate_text(json.dumps(one_node))) == {("error", "no-edges", None)}
    graph, problems = read_graph(json.dumps(empty))  # a site being built up still loads
    assert graph.nodes == {} and problems == []
    assert not [p for p in validate_text(json.dumps(square_graph_doc()))
                if p.severity == "error"]


@pytest.mark.parametrize("number", ["NaN", "Infinity", "-Infinity"])
def test_nan_and_infinity_are_not_json(number):
    text = json.dumps(square_graph_doc()).replace('"cost": ', "").replace(
        "[10.0, 0.0]]", f"[10.0, {number}]]", 1)
    assert number in text
    with pytest.raises(GraphError) as err:
        read_graph(text)
    assert [p.code for p in err.value.problems] == ["invalid-json"]
    assert f"{number} is not a JSON number" in str(err.value)


def test_atomic_write_keeps_the_file_mode(tmp_path):
    path = tmp_path / "graph.geojson"
    path.write_text("old")
    for mode in (0o644, 0o640, 0o664):
        path.chmod(mode)
        write_atomic(path, "new")
        assert path.stat().st_mode & 0o777 == mode and path.read_text() == "new"
    previous = os.umask(0o027)
    try:
        write_atomic(tmp_path / "fresh.geojson", "made")  # a new file: 0666 less the umask
    finally:
        os.umask(previous)
    assert (tmp_path / "fresh.geojson").stat().st_mode & 0o777 == 0o640


def test_node_labels_read_well():
    graph, _ = read_graph(json.dumps(square_graph_doc()))
    graph.update_node_metadata(4, {"goal": True})
    assert graph.nodes[3].label == "Cafe Corner (node 3)"
    assert graph.nodes[4].label == "node 4" and graph.nodes[4].goal_name == "node 4"
    assert graph.nodes[4].name is None
    assert graph.nodes[1].label == "node 1" and graph.nodes[1].goal_name is None


def test_ids_written_as_integral_floats_load():
    """Some GIS tools write every number as a float; Nav2's reader takes 2.0 as the id 2."""
    doc = square_graph_doc()
    doc["features"][1]["properties"]["id"] = 2.0
    doc["features"][5]["properties"]["startid"] = 1.0  # edge 100: 1 -> 2
    graph, problems = read_graph(json.dumps(doc))
    assert not [p for p in problems if p.severity == "error"]
    assert 2 in graph.nodes and type(next(iter(graph.edges_with_id(100))).start) is int
    assert json.loads(dumps_graph(graph)) == doc  # kept as written
    doc["features"][1]["properties"]["id"] = 2.5
    assert ("error", "invalid-id", None) in codes(validate_text(json.dumps(doc)))
