"""A site drawn flat, as the review page's map background: the graph's edges and nodes, and the
footprints of the twin's buildings (read from its world file, not compiled)."""

import functools
import math
import xml.etree.ElementTree as ET
from pathlib import Path

from app.autonomy.graph import NavGraph

MIN_BUILDING_HALF_HEIGHT = 1.0  # m: boxes taller than 2 m standing in the world are buildings
MAX_FOOTPRINTS = 5000


def graph_drawing(graph: NavGraph) -> dict:
    """Edges as straight segments between their nodes (drawn once for a two-way pair), nodes
    with their goal names."""
    seen: set[tuple[int, int]] = set()
    segments = []
    for edge in graph.edges:
        a, b = graph.nodes.get(edge.start), graph.nodes.get(edge.end)
        pair = (min(edge.start, edge.end), max(edge.start, edge.end))
        if a is None or b is None or pair in seen:
            continue
        seen.add(pair)
        segments.append([round(a.x, 2), round(a.y, 2), round(b.x, 2), round(b.y, 2)])
    nodes = [{"id": n.id, "x": round(n.x, 2), "y": round(n.y, 2), "goal": n.goal_name}
             for n in graph.nodes.values()]
    return {"segments": segments, "nodes": nodes}


def building_footprints(world_xml: Path) -> list[list[float]]:
    """[x_min, y_min, x_max, y_max] of the axis-aligned boxes taller than 2 m placed directly in
    the world body (a twin's facades); rotated or nested geoms are left out. [] when the file
    cannot be read."""
    try:
        stat = world_xml.stat()
    except OSError:
        return []
    return _footprints(str(world_xml), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=8)
def _footprints(path: str, _mtime_ns: int, _size: int) -> list[list[float]]:
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return []
    out = []
    for body in root.iter("worldbody"):
        for geom in body.findall("geom"):
            if geom.get("type") != "box" or any(geom.get(k) for k in (
                    "euler", "quat", "axisangle", "xyaxes", "zaxis", "fromto")):
                continue
            size, pos = _numbers(geom.get("size")), _numbers(geom.get("pos") or "0 0 0")
            if len(size) != 3 or len(pos) != 3 or size[2] < MIN_BUILDING_HALF_HEIGHT:
                continue
            out.append([round(pos[0] - size[0], 2), round(pos[1] - size[1], 2),
                        round(pos[0] + size[0], 2), round(pos[1] + size[1], 2)])
            if len(out) >= MAX_FOOTPRINTS:
                return out
    return out


def _numbers(text: str | None) -> list[float]:
    try:
        values = [float(v) for v in (text or "").split()]
    except ValueError:
        return []
    return values if all(math.isfinite(v) for v in values) else []
