"""Small sites and graphs for the navigation, service, view and CLI tests.

The square graph (map-frame metres; two-way unless marked):

    4 (0, 11) ---- 3 (10, 10)
    |          /   |
    |   one-way    |
    |  1 -> 3      |
    1 (0, 0) ----- 2 (10, 0) --one-way--> 5 (20, 0)

    1-2: 10 m, 2-3: 10 m, 3-4: hypot(10, 1) m, 4-1: 11 m,
    1->3: hypot(10, 10) m at speed_limit 0.5 (cost 2 * 14.142), 2->5: 10 m (5 is a dead end).
"""

import json
import math
import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

SQUARE_NODES = {1: (0.0, 0.0), 2: (10.0, 0.0), 3: (10.0, 10.0), 4: (0.0, 11.0), 5: (20.0, 0.0)}
DIAGONAL = math.hypot(10.0, 10.0)
SIDE_34 = math.hypot(10.0, 1.0)

TINY_WORLD = """<mujoco model="tiny">
  <asset>
    <material name="asphalt" rgba="0.3 0.3 0.32 1"/>
    <material name="brick" rgba="0.7 0.35 0.25 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 30" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="box" size="40 40 0.05" pos="5 5 -0.05" material="asphalt"/>
    <geom name="house" type="box" size="2 2 3" pos="5 5 3" material="brick"/>
    <geom name="pole" type="cylinder" size="0.2 2" pos="-5 -5 2" rgba="0.2 0.6 0.2 1"/>
    <body name="kiosk" pos="15 8 0">
      <geom name="kiosk_roof" type="capsule" size="0.5 1" pos="0 0 2" euler="90 0 0"
            material="brick"/>
    </body>
  </worldbody>
</mujoco>
"""


def node_feature(node_id: int, x: float, y: float, **metadata) -> dict:
    props: dict = {"id": node_id, "frame": "map"}
    if metadata:
        props["metadata"] = metadata
    return {"type": "Feature", "properties": props,
            "geometry": {"type": "Point", "coordinates": [x, y]}}


def edge_feature(edge_id: int, start: int, end: int, nodes: dict, **props) -> dict:
    coords = [list(nodes[start]), list(nodes[end])] if start in nodes and end in nodes else [
        [0.0, 0.0], [1.0, 1.0]]
    return {"type": "Feature", "properties": {"id": edge_id, "startid": start, "endid": end,
                                              **props},
            "geometry": {"type": "MultiLineString", "coordinates": [coords]}}


def square_graph_doc() -> dict:
    nodes = SQUARE_NODES
    features = [node_feature(1, *nodes[1]), node_feature(2, *nodes[2]),
                node_feature(3, *nodes[3], goal=True, name="Cafe Corner"),
                node_feature(4, *nodes[4]), node_feature(5, *nodes[5], name="Dead End")]
    edge_id = 100
    for a, b in ((1, 2), (2, 3), (3, 4), (4, 1)):
        features.append(edge_feature(edge_id, a, b, nodes))
        features.append(edge_feature(edge_id + 1, b, a, nodes))
        edge_id += 2
    features.append(edge_feature(200, 1, 3, nodes, metadata={"speed_limit": 0.5}))
    features.append(edge_feature(201, 2, 5, nodes))
    return {"type": "FeatureCollection", "name": "square",
            "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}},
            "features": features}


SITE_TOML = """[site]
name = "{name}"
description = "A test site"

[origin]
lat = 47.4125
lon = 8.5625
alt = 432.0

[bounds]
x_min = -20.0
x_max = 30.0
y_min = -20.0
y_max = 30.0

[spawn]
x = 1.0
y = -1.0
yaw = 0.0
"""


def write_site(maps_dir: Path, name: str = "test", graph: dict | None = None,
               world_xml: str = TINY_WORLD) -> Path:
    """A site folder with site.toml, world.xml and (if given) graph.geojson."""
    folder = Path(maps_dir) / name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "site.toml").write_text(SITE_TOML.format(name=name))
    (folder / "world.xml").write_text(world_xml)
    if graph is not None:
        (folder / "graph.geojson").write_text(json.dumps(graph, indent=1) + "\n")
    return folder


def service_settings(tmp_path: Path, **overrides):
    """Settings for a service on a tmp maps folder holding site "test" (the square graph) and
    site "bare" (no graph file yet), with its store in tmp_path/data. Missions stay queued
    unless `run_missions=True` is given (the tests of the worker)."""
    from app.settings import Settings

    overrides.setdefault("run_missions", False)
    maps = tmp_path / "maps"
    if not (maps / "test").is_dir():
        write_site(maps, "test", square_graph_doc())
        write_site(maps, "bare")
    return Settings(maps=maps, data_dir=tmp_path / "data", _env_file=None, **overrides)


def free_port() -> int:
    """A TCP port free on 127.0.0.1 right now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def serving(app) -> Iterator[str]:
    """Serve an ASGI app with uvicorn on a free loopback port in a thread; yields its URL."""
    import uvicorn

    port = free_port()
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port,
                                           log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.time() + 20
    while not server.started and time.time() < deadline:
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=10)
