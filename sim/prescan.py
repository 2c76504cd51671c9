"""The prescan: a simulated survey of the twin, as a handheld scanner carried along the streets.

A 32-beam scanner ~1.6 m above the ground takes static 360 deg scans every few metres along
the site's navigation graph (the walkable network); the union is voxel-downsampled to ~5 cm
and written as float32 PLY. Seeded, so the same twin always gives the same file.
"""

import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from sim.pointcloud import voxel_downsample, write_ply
from sim.robot import constants as rc
from sim.sensors import LidarSpec, beam_directions
from sim.site import Site, SiteError
from sim.world import build_model, ground_height

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SurveyConfig:
    scanner_height: float = 1.6  # m above the ground
    station_spacing: float = 4.0  # m along the walkable network
    voxel_size: float = 0.05  # m
    max_range: float = 30.0  # m
    range_noise_std: float = 0.005  # m (a survey-grade scanner)
    beams: int = 32
    elevation_deg: tuple[float, float] = (-45.0, 60.0)  # swung by hand: a tall field of view
    azimuth_steps: int = 1024
    seed: int = 0


def survey_stations(site: Site, spacing: float) -> np.ndarray:
    """(k, 2) scanner positions every `spacing` m along each undirected edge of the graph."""
    try:
        doc = json.loads(site.graph_path.read_text())
        nodes = {f["properties"]["id"]: f["geometry"]["coordinates"][:2]
                 for f in doc["features"] if f["geometry"]["type"] == "Point"}
        pairs = {tuple(sorted((f["properties"]["startid"], f["properties"]["endid"])))
                 for f in doc["features"] if f["geometry"]["type"] != "Point"}
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise SiteError(f"{site.graph_path}: cannot read the graph for the survey: {err}") from err
    stations = [np.array(p, dtype=float) for p in nodes.values()]
    for a, b in sorted(pairs):
        if a not in nodes or b not in nodes:
            continue
        pa, pb = np.array(nodes[a], float), np.array(nodes[b], float)
        pieces = int(np.ceil(np.linalg.norm(pb - pa) / spacing - 1e-9))
        stations += [pa + (pb - pa) * (i / pieces) for i in range(1, pieces)]
    return np.array(stations)


def survey_points(site: Site, config: SurveyConfig | None = None) -> np.ndarray:
    """The voxel-filtered union of all station scans, map frame, (N, 3) float64."""
    cfg = config or SurveyConfig()
    model = build_model(site, with_people=False)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    spec = LidarSpec("survey", rc.TOP_LIDAR_SITE,
                     tuple(np.linspace(*cfg.elevation_deg, cfg.beams)), cfg.azimuth_steps,
                     max_range=cfg.max_range)
    dirs = beam_directions(spec).reshape(-1, 3)
    rng = np.random.default_rng(cfg.seed)
    n = len(dirs)
    dist, geomid = np.empty(n), np.empty(n, dtype=np.int32)
    kept: list[np.ndarray] = []
    for x, y in survey_stations(site, cfg.station_spacing):
        origin = np.array([x, y, ground_height(model, data, x, y) + cfg.scanner_height])
        yaw = rng.uniform(0, 2 * np.pi)
        c, s = np.cos(yaw), np.sin(yaw)
        world_dirs = dirs @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T
        mujoco.mj_multiRay(model, data, origin, world_dirs.ravel(), rc.LIDAR_GEOMGROUP, 1, -1,
                           geomid, dist, None, n, cfg.max_range)
        hit = geomid >= 0
        ranges = dist[hit] + rng.normal(0.0, cfg.range_noise_std, hit.sum())
        kept.append(voxel_downsample(origin + world_dirs[hit] * ranges[:, None],
                                     cfg.voxel_size))
    return voxel_downsample(np.concatenate(kept), cfg.voxel_size)


def ensure_prescan(site: Site) -> Path:
    """The site's prescan, surveyed now (deterministically) if the file is not there yet.

    The default site's cloud (~9 M points, ~110 MB at 5 cm) is too large to commit, so it is
    produced on first use; a user's own prescan.ply is never overwritten.
    """
    if not site.prescan_path.is_file():
        log.info("no prescan for site %s yet: surveying the twin (about a minute)", site.name)
        survey_site(site)
    return site.prescan_path


def survey_site(site: Site, config: SurveyConfig | None = None) -> dict:
    """Survey a site and write its prescan.ply; returns a summary."""
    start = time.perf_counter()
    cfg = config or SurveyConfig()
    points = survey_points(site, cfg)
    write_ply(site.prescan_path, points)
    return {"site": site.name, "path": str(site.prescan_path), "points": int(len(points)),
            "stations": int(len(survey_stations(site, cfg.station_spacing))),
            "voxel_m": cfg.voxel_size, "bytes": site.prescan_path.stat().st_size,
            "seconds": round(time.perf_counter() - start, 1)}
