"""The `flat` site's navigation graph: a 9 x 9 grid at 10 m over the open plaza.

`python -m sim.sites.flat_plaza [MAPS_DIR]` writes MAPS_DIR/flat/graph.geojson (committed);
site.toml and world.xml of the flat site are hand-written.
"""

import sys
from pathlib import Path

from sim.sites.nav_graph import NavGraphBuilder

GOALS = {(0, 0): "Centre", (40, 40): "North-east corner", (-40, -40): "South-west corner"}


def generate(maps_dir: Path) -> Path:
    graph = NavGraphBuilder(name="flat")
    ids = {}
    for x in range(-40, 41, 10):
        for y in range(-40, 41, 10):
            name = GOALS.get((x, y))
            ids[x, y] = graph.goal(x, y, name) if name else graph.node(x, y)
    for (x, y), node in ids.items():
        for nx_, ny_ in ((x + 10, y), (x, y + 10)):
            if (nx_, ny_) in ids:
                graph.connect(node, ids[nx_, ny_], surface="paving")
    path = maps_dir / "flat" / "graph.geojson"
    graph.write(path)
    return path


if __name__ == "__main__":
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parents[2] / "maps"
    print(generate(root))  # noqa: T201
