"""Capability-aware routing: edges beyond what the committed LLC measurably does are closed."""

import json
import subprocess
import sys

from app.autonomy.capabilities import Capabilities, edges_beyond, exceeded_limit
from app.autonomy.graph import load_graph
from sim.site import default_maps_dir

LLC = Capabilities(max_step_up_m=0.167, max_step_down_m=0.4, max_slope_deg=25.0,
                   max_stair_riser_m=0.067)


class _Edge:
    def __init__(self, **metadata):
        self.metadata = metadata


def test_limits_by_hand():
    assert exceeded_limit(_Edge(surface="stairs", step_height_m=0.08), LLC) == \
        "stair riser 0.08 m > the LLC's 0.067 m"
    assert exceeded_limit(_Edge(surface="stairs", step_height_m=0.05), LLC) is None
    assert exceeded_limit(_Edge(step_height_m=0.15), LLC) is None  # a curb-like step
    assert exceeded_limit(_Edge(step_height_m=0.2), LLC) == "step 0.2 m > the LLC's 0.167 m"
    assert exceeded_limit(_Edge(slope_deg=18.0), LLC) is None
    assert exceeded_limit(_Edge(slope_deg=30.0), LLC) == "slope 30 deg > the LLC's 25 deg"
    assert exceeded_limit(_Edge(surface="sidewalk"), LLC) is None


def test_the_committed_llc_cannot_take_the_default_sites_stairs_or_its_dock():
    caps = Capabilities.of_committed_llc()
    assert caps.max_stair_riser_m < 0.1  # stairs stop at 8-10 cm risers
    graph = load_graph(default_maps_dir() / "default" / "graph.geojson")
    closed = edges_beyond(graph, caps)
    stairs = {e.id for e in graph.edges if e.metadata.get("surface") == "stairs"}
    assert stairs and stairs <= closed.keys()
    ramps = {e.id for e in graph.edges if e.metadata.get("surface") == "ramp"}
    assert not ramps & closed.keys()  # 15 and 18 deg ramps are within 25 deg


def test_the_route_to_the_post_office_takes_the_ramp_never_the_stairs():
    out = subprocess.run([sys.executable, "-m", "cli.main", "route", "--site", "default",
                          "--from", "0", "--to", "20", "--json"], capture_output=True,
                         text=True, check=True)
    route = json.loads(out.stdout)
    graph = load_graph(default_maps_dir() / "default" / "graph.geojson")
    surfaces = {graph.edges_with_id(e)[0].metadata.get("surface") for e in route["edges"]}
    assert "ramp" in surfaces and "stairs" not in surfaces
    assert [a["edge"] for a in route["avoided"]] == [10036]  # the podium's stairs
    assert "stair riser" in route["avoided"][0]["reason"]
    everything = subprocess.run([sys.executable, "-m", "cli.main", "route", "--site",
                                 "default", "--from", "0", "--to", "20", "--any-edge", "--json"],
                                capture_output=True, text=True, check=True)
    assert 10036 in json.loads(everything.stdout)["edges"]
