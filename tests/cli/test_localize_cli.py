import json
import sys
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "app"))
from perception_scenes import Scanner, open_scene, prescan_of  # noqa: E402

from app.autonomy.localization import pose_from_xyz_rpy  # noqa: E402
from app.autonomy.pointcloud_io import write_ply  # noqa: E402
from cli.main import app  # noqa: E402

runner = CliRunner()


@pytest.fixture(scope="module")
def clouds(tmp_path_factory):
    folder = tmp_path_factory.mktemp("clouds")
    boxes = open_scene()
    write_ply(folder / "map.ply", prescan_of(boxes, spacing=0.05, extent=15.0))
    truth = pose_from_xyz_rpy(1.0, 2.0, 0.9, 0.0, 0.0, 0.25)
    write_ply(folder / "scan.ply", Scanner(boxes, seed=5).scan(truth).points)
    return folder, truth


def test_localize_prints_the_transform_and_health(clouds):
    folder, truth = clouds
    result = runner.invoke(app, ["localize", "--map", str(folder / "map.ply"), "--scan",
                                 str(folder / "scan.ply"), "--init", "1.3,2.2,0.9,0,0,0.2",
                                 "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert set(out) >= {"transform", "fitness", "rmse", "degeneracy", "status", "ms"}
    np.testing.assert_allclose(np.array(out["transform"]), truth, atol=0.02)
    assert out["status"] == "OK" and out["fitness"] > 0.9


@pytest.mark.parametrize("which, content, reason", [
    ("map", None, "no such file"),
    ("scan", b"", "empty file"),
    ("scan", b"ply\nformat binary_little_endian 1.0\nelement vertex 9\nproperty float x\n"
             b"property float y\nproperty float z\nend_header\n\0\0", "truncated"),
])
def test_bad_files_are_named(clouds, tmp_path, which, content, reason):
    folder, _ = clouds
    bad = tmp_path / f"bad_{which}.ply"
    if content is not None:
        bad.write_bytes(content)
    paths = {"map": folder / "map.ply", "scan": folder / "scan.ply", which: bad}
    result = runner.invoke(app, ["localize", "--map", str(paths["map"]), "--scan",
                                 str(paths["scan"])])
    assert result.exit_code != 0
    assert str(bad) in result.stderr and reason in result.stderr


def test_bad_init_is_refused(clouds):
    folder, _ = clouds
    result = runner.invoke(app, ["localize", "--map", str(folder / "map.ply"), "--scan",
                                 str(folder / "scan.ply"), "--init", "1,2,3"])
    assert result.exit_code != 0 and "--init" in result.stderr
