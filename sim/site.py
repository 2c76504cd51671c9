"""Sites: one folder per site under the maps folder, described by `site.toml` (DESIGN.md).

    [site]    name, description
    [origin]  lat, lon (degrees), alt (m): the geographic point of the map frame's origin
    [bounds]  x_min, x_max, y_min, y_max (m, map frame)
    [spawn]   x, y, yaw (m, m, rad)
    [files]   world, graph, prescan (file names inside the site folder)
    [[pedestrians]]  name, speed (m/s), loop (bool), waypoints = [[x, y], ...]

`load_site` validates everything and raises `SiteError` naming the file and the field.
"""

import math
import os
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

SITE_FILE = "site.toml"
SITE_NAME_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")
EARTH_RADIUS = 6_378_137.0  # WGS-84 equatorial radius, m


class SiteError(ValueError):
    """A site that cannot be used; the message names the file and the field."""


@dataclass(frozen=True)
class GeoOrigin:
    lat: float
    lon: float
    alt: float = 0.0

    def to_map(self, lat: float, lon: float) -> tuple[float, float]:
        """Local ENU x, y (m) of a lat/lon near the origin (equirectangular, < 1 cm over 1 km)."""
        x = math.radians(lon - self.lon) * EARTH_RADIUS * math.cos(math.radians(self.lat))
        y = math.radians(lat - self.lat) * EARTH_RADIUS
        return x, y

    def to_geo(self, x: float, y: float) -> tuple[float, float]:
        """Inverse of `to_map`: (lat, lon) in degrees."""
        lat = self.lat + math.degrees(y / EARTH_RADIUS)
        lon = self.lon + math.degrees(x / (EARTH_RADIUS * math.cos(math.radians(self.lat))))
        return lat, lon


@dataclass(frozen=True)
class Bounds:
    x_min: float
    x_max: float
    y_min: float
    y_max: float

    def contains(self, x: float, y: float) -> bool:
        return self.x_min <= x <= self.x_max and self.y_min <= y <= self.y_max


@dataclass(frozen=True)
class Pose2D:
    x: float
    y: float
    yaw: float = 0.0


@dataclass(frozen=True)
class PedestrianRoute:
    name: str
    waypoints: tuple[tuple[float, float], ...]
    speed: float = 1.0
    loop: bool = True


@dataclass(frozen=True)
class Site:
    name: str
    description: str
    folder: Path
    origin: GeoOrigin
    bounds: Bounds
    spawn: Pose2D
    world_file: str = "world.xml"
    graph_file: str = "graph.geojson"
    prescan_file: str = "prescan.ply"
    pedestrians: tuple[PedestrianRoute, ...] = field(default_factory=tuple)

    @property
    def world_path(self) -> Path:
        return self.folder / self.world_file

    @property
    def graph_path(self) -> Path:
        return self.folder / self.graph_file

    @property
    def prescan_path(self) -> Path:
        return self.folder / self.prescan_file


def default_maps_dir() -> Path:
    """`CITYNAV_MAPS` if set, else the repository's `maps/`."""
    env = os.environ.get("CITYNAV_MAPS")
    return Path(env) if env else Path(__file__).resolve().parent.parent / "maps"


def list_sites(maps_dir: Path | None = None) -> list[str]:
    """Names of the folders under the maps folder that hold a site.toml."""
    root = Path(maps_dir) if maps_dir else default_maps_dir()
    if not root.is_dir():
        return []
    return sorted(p.name for p in root.iterdir() if (p / SITE_FILE).is_file())


def site_folder(name: str, maps_dir: Path | None = None) -> Path:
    """The folder of a site; refuses names that could leave the maps folder."""
    if not SITE_NAME_PATTERN.match(name):
        raise SiteError(f"invalid site name {name!r}: use letters, digits, '-' and '_'")
    root = Path(maps_dir) if maps_dir else default_maps_dir()
    return root / name


def load_site(name: str, maps_dir: Path | None = None) -> Site:
    """Read and validate `maps/<name>/site.toml`."""
    folder = site_folder(name, maps_dir)
    path = folder / SITE_FILE
    if not path.is_file():
        known = ", ".join(list_sites(maps_dir)) or "none"
        raise SiteError(f"{path}: no such site file (sites here: {known})")
    try:
        doc = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as err:
        raise SiteError(f"{path}: not valid TOML: {err}") from err
    return _parse_site(doc, folder, path)


def _parse_site(doc: dict, folder: Path, path: Path) -> Site:
    def table(key: str) -> dict:
        value = doc.get(key)
        if not isinstance(value, dict):
            raise SiteError(f"{path}: missing table [{key}]")
        return value

    def number(tbl: dict, tname: str, key: str, default: float | None = None) -> float:
        value = tbl.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(
            value
        ):
            raise SiteError(f"{path}: field {tname}.{key} must be a finite number, got {value!r}")
        return float(value)

    meta = table("site")
    name = meta.get("name")
    if not isinstance(name, str) or not name:
        raise SiteError(f"{path}: field site.name must be a non-empty string")
    origin_t = table("origin")
    origin = GeoOrigin(*(number(origin_t, "origin", k, d) for k, d in
                         (("lat", None), ("lon", None), ("alt", 0.0))))
    if not (-90 <= origin.lat <= 90 and -180 <= origin.lon <= 180):
        raise SiteError(f"{path}: field origin.lat/lon out of range ({origin.lat}, {origin.lon})")
    bounds_t = table("bounds")
    bounds = Bounds(*(number(bounds_t, "bounds", k) for k in ("x_min", "x_max", "y_min", "y_max")))
    if bounds.x_min >= bounds.x_max or bounds.y_min >= bounds.y_max:
        raise SiteError(f"{path}: field bounds is empty (min must be below max)")
    spawn_t = table("spawn")
    spawn = Pose2D(number(spawn_t, "spawn", "x"), number(spawn_t, "spawn", "y"),
                   number(spawn_t, "spawn", "yaw", 0.0))
    if not bounds.contains(spawn.x, spawn.y):
        raise SiteError(f"{path}: field spawn ({spawn.x}, {spawn.y}) lies outside bounds")
    files_t = doc.get("files", {})
    if not isinstance(files_t, dict):
        raise SiteError(f"{path}: field files must be a table")
    file_names = {}
    for key, default in (("world", "world.xml"), ("graph", "graph.geojson"),
                         ("prescan", "prescan.ply")):
        value = files_t.get(key, default)
        if not isinstance(value, str) or "/" in value or "\\" in value or value.startswith("."):
            raise SiteError(f"{path}: field files.{key} must be a plain file name, got {value!r}")
        file_names[key] = value
    peds = tuple(_parse_pedestrian(p, i, path) for i, p in enumerate(doc.get("pedestrians", [])))
    return Site(name=name, description=str(meta.get("description", "")), folder=folder,
                origin=origin, bounds=bounds, spawn=spawn, world_file=file_names["world"],
                graph_file=file_names["graph"], prescan_file=file_names["prescan"],
                pedestrians=peds)


def _parse_pedestrian(entry: object, index: int, path: Path) -> PedestrianRoute:
    where = f"{path}: field pedestrians[{index}]"
    if not isinstance(entry, dict):
        raise SiteError(f"{where} must be a table")
    points = entry.get("waypoints")
    ok = isinstance(points, list) and len(points) >= 2 and all(
        isinstance(p, list) and len(p) == 2 and all(
            isinstance(c, int | float) and not isinstance(c, bool) for c in p) for p in points)
    if not ok:
        raise SiteError(f"{where}.waypoints must be a list of at least two [x, y] pairs")
    speed = entry.get("speed", 1.0)
    if isinstance(speed, bool) or not isinstance(speed, int | float) or not 0.0 < speed <= 3.0:
        raise SiteError(f"{where}.speed must be in (0, 3] m/s, got {speed!r}")
    return PedestrianRoute(name=str(entry.get("name", f"person_{index}")),
                           waypoints=tuple((float(x), float(y)) for x, y in points),
                           speed=float(speed), loop=bool(entry.get("loop", True)))
