import json

import numpy as np
import pytest

from sim.pointcloud import PointCloudError, read_ply_xyz, voxel_downsample, write_ply
from sim.prescan import SurveyConfig, survey_site, survey_stations
from sim.site import load_site
from tests.conftest import write_site

GRAPH = {"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"id": 0}, "geometry": {"type": "Point",
                                                              "coordinates": [-4.0, 0.0]}},
    {"type": "Feature", "properties": {"id": 1}, "geometry": {"type": "Point",
                                                              "coordinates": [4.0, 0.0]}},
    {"type": "Feature", "properties": {"id": 2, "startid": 0, "endid": 1},
     "geometry": {"type": "LineString", "coordinates": [[-4.0, 0.0], [4.0, 0.0]]}}]}


@pytest.fixture
def room(maps_dir):
    walls = ('<geom name="north" type="box" size="10 0.1 2" pos="0 5.1 2"/>'
             '<geom name="east" type="box" size="0.1 10 2" pos="8.1 0 2"/>')
    folder = write_site(maps_dir, "room", walls)
    (folder / "graph.geojson").write_text(json.dumps(GRAPH))
    return load_site("room", maps_dir)


def test_stations_every_few_metres_along_edges(room):
    stations = survey_stations(room, spacing=2.0)
    xs = sorted(stations[:, 0].tolist())
    assert xs == pytest.approx([-4.0, -2.0, 0.0, 2.0, 4.0])


def test_survey_writes_a_deterministic_float32_cloud_of_the_twin(room):
    cfg = SurveyConfig(station_spacing=4.0, azimuth_steps=256, voxel_size=0.05)
    summary = survey_site(room, cfg)
    first = room.prescan_path.read_bytes()
    points = read_ply_xyz(room.prescan_path)
    assert summary["points"] == len(points) > 1000
    assert b"property float x" in first[:200]
    # Points lie on the twin's surfaces: the ground, the north wall, the east wall.
    on_ground = np.abs(points[:, 2]) < 0.03
    on_north = np.abs(points[:, 1] - 5.0) < 0.03
    on_east = np.abs(points[:, 0] - 8.0) < 0.03
    assert (on_ground | on_north | on_east).all()
    assert on_north.sum() > 100 and on_east.sum() > 100
    # At most one point per 5 cm voxel.
    keys = np.floor(points / 0.05).astype(int)
    assert len(np.unique(keys, axis=0)) == len(points)
    survey_site(room, cfg)
    assert room.prescan_path.read_bytes() == first  # same seed, same file


def test_voxel_downsample_keeps_one_point_per_cell():
    pts = np.array([[0.01, 0.01, 0.01], [0.02, 0.03, 0.04], [0.06, 0.0, 0.0]])
    assert voxel_downsample(pts, 0.05).tolist() == [pts[0].tolist(), pts[2].tolist()]


def test_ply_round_trip_and_clear_errors(tmp_path):
    pts = np.random.default_rng(0).normal(size=(100, 3))
    path = tmp_path / "cloud.ply"
    write_ply(path, pts)
    assert read_ply_xyz(path) == pytest.approx(pts.astype(np.float32))
    with pytest.raises(PointCloudError, match="missing.ply: file not found"):
        read_ply_xyz(tmp_path / "missing.ply")
    (tmp_path / "junk.ply").write_bytes(b"hello world")
    with pytest.raises(PointCloudError, match="junk.ply: not a PLY"):
        read_ply_xyz(tmp_path / "junk.ply")
    path.write_bytes(path.read_bytes()[:-100])
    with pytest.raises(PointCloudError, match="cloud.ply: truncated"):
        read_ply_xyz(path)
    write_ply(path, np.zeros((0, 3)))
    with pytest.raises(PointCloudError, match="empty"):
        read_ply_xyz(path)
