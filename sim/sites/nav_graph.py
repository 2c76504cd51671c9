"""Writes navigation graphs in the Nav2 Route Server GeoJSON format (DESIGN.md)."""

import json
from dataclasses import dataclass, field
from pathlib import Path

EDGE_ID_OFFSET = 10000  # edge ids live in their own range, as in Nav2's sample graphs


@dataclass
class NavGraphBuilder:
    name: str
    nodes: dict[int, tuple[float, float, dict]] = field(default_factory=dict)
    edges: list[tuple[int, int, dict]] = field(default_factory=list)

    def node(self, x: float, y: float, **metadata) -> int:
        node_id = len(self.nodes)
        self.nodes[node_id] = (round(float(x), 3), round(float(y), 3), metadata)
        return node_id

    def goal(self, x: float, y: float, name: str, **metadata) -> int:
        return self.node(x, y, goal=True, name=name, **metadata)

    def connect(self, a: int, b: int, both_ways: bool = True, **metadata) -> None:
        self.edges.append((a, b, metadata))
        if both_ways:
            self.edges.append((b, a, metadata))

    def chain(self, ids: list[int], closed: bool = False, **metadata) -> None:
        pairs = list(zip(ids, ids[1:], strict=False)) + ([(ids[-1], ids[0])] if closed else [])
        for a, b in pairs:
            self.connect(a, b, **metadata)

    def to_geojson(self) -> dict:
        features = []
        for node_id, (x, y, meta) in self.nodes.items():
            props = {"id": node_id, "frame": "map"}
            if meta:
                props["metadata"] = meta
            features.append({"type": "Feature", "properties": props,
                             "geometry": {"type": "Point", "coordinates": [x, y]}})
        for k, (a, b, meta) in enumerate(self.edges):
            props = {"id": EDGE_ID_OFFSET + k, "startid": a, "endid": b}
            if meta:
                props["metadata"] = meta
            coords = [list(self.nodes[a][:2]), list(self.nodes[b][:2])]
            features.append({"type": "Feature", "properties": props,
                             "geometry": {"type": "MultiLineString", "coordinates": [coords]}})
        return {"type": "FeatureCollection", "name": self.name,
                "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}},
                "features": features}

    def write(self, path: Path) -> None:
        """One feature per line, the layout the service writes back (app/autonomy/graph.py)."""
        doc = self.to_geojson()
        head = json.dumps({k: v for k, v in doc.items() if k != "features"})[:-1]
        rows = ",\n".join(json.dumps(f) for f in doc["features"])
        path.write_text(f'{head}, "features": [\n{rows}\n]}}\n')
