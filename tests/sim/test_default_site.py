"""The default city site: what the issue asks of it, checked on the committed files."""

import json

import mujoco
import numpy as np
import pytest

from sim.site import load_site
from sim.sites import default_city
from sim.world import build_model

_WORLD = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)


@pytest.fixture(scope="module")
def site(request):
    from pathlib import Path
    return load_site("default", Path(__file__).resolve().parents[2] / "maps")


@pytest.fixture(scope="module")
def model_data(site):
    model = build_model(site, with_people=False)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


@pytest.fixture(scope="module")
def graph(site):
    doc = json.loads(site.graph_path.read_text())
    nodes = {f["properties"]["id"]: f for f in doc["features"]
             if f["geometry"]["type"] == "Point"}
    edges = [f["properties"] for f in doc["features"] if f["geometry"]["type"] != "Point"]
    return nodes, edges


def test_generated_files_are_reproducible(site, tmp_path):
    folder = default_city.generate(tmp_path)
    for name in ("site.toml", "world.xml", "graph.geojson"):
        assert (folder / name).read_bytes() == (site.folder / name).read_bytes(), name


def test_graph_size_and_goals_spread(graph):
    nodes, edges = graph
    assert len(nodes) >= 60
    goals = [n for n in nodes.values() if n["properties"].get("metadata", {}).get("goal")]
    assert len(goals) >= 13
    assert all(g["properties"]["metadata"]["name"] for g in goals)
    xy = np.array([g["geometry"]["coordinates"] for g in goals])
    quadrants = {(x > 0, y > 0) for x, y in xy}
    assert len(quadrants) == 4 and np.ptp(xy[:, 0]) > 150 and np.ptp(xy[:, 1]) > 100
    starts = {(e["startid"], e["endid"]) for e in edges}
    assert all((b, a) in starts for a, b in starts)  # every path is walkable both ways


def _height(model, data, x, y, top):
    """Height of what a robot meets at (x, y): canopies (tree crowns, the arcade roof) above
    3.5 m are looked under, everything else (a wall, a bench) counts."""
    gid = np.zeros(1, dtype=np.int32)
    h = top - mujoco.mj_ray(model, data, np.array([x, y, top]), np.array([0, 0, -1.0]),
                            _WORLD, 1, -1, gid)
    canopy = model.geom_matid[gid[0]] == model.material("foliage").id or (
        model.geom(int(gid[0])).name == "arcade_roof")
    if h > 3.5 and canopy:
        return _height(model, data, x, y, 3.5)
    return h


def test_every_edge_is_traversable_by_the_robot(model_data, graph):
    """Along each edge, a robot-wide strip never meets a wall or an edge above its step."""
    model, data = model_data
    nodes, edges = graph
    for e in edges[::2]:  # one of each two-way pair
        a = np.array(nodes[e["startid"]]["geometry"]["coordinates"])
        b = np.array(nodes[e["endid"]]["geometry"]["coordinates"])
        meta = e.get("metadata", {})
        top = 40.0
        axis = (b - a) / np.linalg.norm(b - a)
        side = np.array([-axis[1], axis[0]]) * 0.3
        samples = [a + t * (b - a) for t in np.linspace(0, 1, int(np.linalg.norm(b - a) / 0.2))]
        h = np.array([max(_height(model, data, *(p + s), top) for s in (-side, 0, side))
                      for p in samples])
        allowed = meta.get("step_height_m", 0.15)
        assert np.abs(np.diff(h)).max() <= allowed + 0.01, e
        assert h.max() < 1.5, e  # highest platform: the 1.2 m hill on a 12 cm curb


def _geom_box(model, name):
    g = model.geom(name)
    return np.array(g.pos), np.array(g.size)


def test_features_of_an_urban_delivery_area(model_data, site):
    model, data = model_data
    # Arcade: 30 m long, 2.5 m wide, covered.
    _, roof = _geom_box(model, "arcade_roof")
    assert 2 * roof[0] == pytest.approx(30.0) and 2 * roof[1] == pytest.approx(2.5)
    # Door-width gate: robot width + 20 cm between the two wall pieces.
    (pw, sw), (pe, se) = _geom_box(model, "gate_wall_w"), _geom_box(model, "gate_wall_e")
    gap = (pe[0] - se[0]) - (pw[0] + sw[0])
    assert gap == pytest.approx(default_city.ROBOT_WIDTH + 0.2)
    # Curbs between 5 and 15 cm on every block.
    for ci in range(4):
        for ri in range(3):
            name = "plaza" if (ci, ri) == (1, 1) else f"block_{ci}_{ri}"
            pos, size = _geom_box(model, name)
            assert 0.05 <= pos[2] + size[2] <= 0.15
    # Edges of 20 cm and 50 cm, stairs of ~17 cm, slopes of 10-20 deg.
    block = _geom_box(model, "block_3_2")
    base = block[0][2] + block[1][2]
    for name, rise in (("step_20cm", 0.2), ("dock_50cm", 0.5)):
        pos, size = _geom_box(model, name)
        assert pos[2] + size[2] - base == pytest.approx(rise)
    for name, slope in (("terrace_ramp", 15), ("podium_ramp", 18), ("hill_10deg", 10),
                        ("hill_20deg", 20)):
        normal = data.geom_xmat[model.geom(name).id].reshape(3, 3)[:, 2]
        assert np.degrees(np.arccos(normal[2])) == pytest.approx(slope, abs=0.01)
    steps = [model.geom(i).name for i in range(model.ngeom)]
    assert sum(name.startswith("terrace_stairs_step") for name in steps) == 6
    # Lower friction on grass and gravel.
    assert model.geom("plaza_grass").friction[0] < model.geom("ground").friction[0]
    assert model.geom("plaza_gravel").friction[0] < model.geom("ground").friction[0]


def _crosses(p1, p2, q1, q2) -> bool:
    """Do segments p1-p2 and q1-q2 intersect (proper or touching)?"""
    def orient(a, b, c):
        return np.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    return (orient(p1, p2, q1) != orient(p1, p2, q2)
            and orient(q1, q2, p1) != orient(q1, q2, p2))


def test_pedestrian_routes_cross_the_graph(site, graph):
    nodes, edges = graph
    xy = {i: np.array(n["geometry"]["coordinates"]) for i, n in nodes.items()}
    segments = [(xy[e["startid"]], xy[e["endid"]]) for e in edges[::2]]
    for route in site.pedestrians:
        wp = np.array(route.waypoints + ((route.waypoints[0],) if route.loop else ()))
        crossings = sum(_crosses(a, b, q1, q2) for a, b in zip(wp, wp[1:], strict=False)
                        for q1, q2 in segments)
        assert crossings >= 1, route.name
        assert 0.5 <= route.speed <= 1.5


def test_wheels_feel_the_lower_friction_of_grass(site):
    from sim.world import World

    world = World(site, lidars=(), with_people=False)
    world.reset(x=-41.0, y=13.0)  # on the plaza lawn
    world.step(40)
    data, model = world.data, world.model
    wheel_geoms = set(world.index.wheel_geoms.tolist())
    grass = model.geom("plaza_grass").id
    frictions = [data.contact.friction[i][0] for i in range(data.ncon)
                 if {int(data.contact.geom[i][0]), int(data.contact.geom[i][1])}
                 & wheel_geoms and grass in data.contact.geom[i]]
    assert len(frictions) >= 4
    assert frictions == pytest.approx([model.geom_friction[grass][0]] * len(frictions))
    assert model.geom_friction[grass][0] == pytest.approx(0.45)


def test_ground_under_the_arcade_roof_is_its_floor(site, model_data):
    from sim.pedestrians import PERSON_HEIGHT
    from sim.world import World, ground_height

    model, data = model_data
    block = _geom_box(model, "block_2_0")
    floor = block[0][2] + block[1][2]
    assert ground_height(model, data, 27.5, -53.5) == pytest.approx(floor)
    world = World(site, lidars=())
    walker = [r.name for r in site.pedestrians].index("arcade_walker")
    mocap = world.model.body(f"person_{walker}").mocapid[0]
    for _ in range(int(15.0 / 0.02)):  # 15 s: from the west end through the arcade
        world.step(8)
        x = world.data.mocap_pos[mocap][0]
        if 13.0 < x < 42.0:  # under the roof
            assert world.data.mocap_pos[mocap][2] == pytest.approx(floor + PERSON_HEIGHT / 2)
