"""`citynav localize`: register one scan against a map cloud (any PLY or PCD)."""

import time
from pathlib import Path

import numpy as np
import typer

from cli.common import JsonOption, MapsOption, emit, fail


def register(app: typer.Typer) -> None:
    app.command("localize")(localize)


def localize(map_path: Path = typer.Option(..., "--map", help="Map point cloud (.ply/.pcd)."),
             scan_path: Path = typer.Option(..., "--scan", help="Scan point cloud (.ply/.pcd)."),
             init: str = typer.Option("0,0,0,0,0,0", "--init",
                                      help="Initial guess X,Y,Z,ROLL,PITCH,YAW (m, rad): "
                                           "the scan's pose in the map."),
             maps: MapsOption = None, as_json: JsonOption = False) -> None:
    """Register one scan against a map; print the 4x4 transform (map <- scan) and health."""
    from app.autonomy.localization import PrescanMap, pose_from_xyz_rpy, register_once
    from app.autonomy.pointcloud_io import PointCloudError, read_point_cloud

    try:
        values = [float(v) for v in init.split(",")]
    except ValueError:
        values = []
    if len(values) != 6 or not np.all(np.isfinite(values)):
        fail(f"--init must be six numbers X,Y,Z,ROLL,PITCH,YAW, got {init!r}")
    try:
        map_points = read_point_cloud(map_path)
        scan_points = read_point_cloud(scan_path)
    except PointCloudError as err:
        fail(str(err))
    start = time.perf_counter()
    prescan = PrescanMap.from_points(map_points)
    prepared = time.perf_counter()
    pose, health, status = register_once(prescan, scan_points, pose_from_xyz_rpy(*values))
    emit({"transform": np.round(pose, 6).tolist(), "fitness": round(health.fitness, 4),
          "rmse": round(health.rmse, 4) if np.isfinite(health.rmse) else None,
          "degeneracy": round(health.degeneracy, 4),
          "degenerate_direction": np.round(health.direction, 4).tolist(),
          "status": status.value, "ms": round((time.perf_counter() - prepared) * 1e3, 1),
          "map_ms": round((prepared - start) * 1e3, 1), "map_points": int(len(map_points)),
          "scan_points": int(len(scan_points))}, as_json)
