import json
import subprocess
import sys

import pytest

from policies.checkpoints import CHECKPOINT_DIR


def run(*args):
    return subprocess.run([sys.executable, "-m", "cli.main", *args], capture_output=True,
                          text=True, timeout=300)


def test_bad_command_is_refused_with_a_reason():
    proc = run("drive", "--site", "flat", "--cmd", "1,2", "--seconds", "1")
    assert proc.returncode != 0 and "VX,VY,WZ" in proc.stderr


def test_unknown_site_is_refused(tmp_path):
    proc = run("drive", "--site", "nowhere", "--cmd", "1,0,0", "--maps", str(tmp_path))
    assert proc.returncode != 0 and "nowhere" in proc.stderr and proc.stdout == ""


@pytest.mark.skipif(not (CHECKPOINT_DIR / "llc_teacher.pt").is_file(), reason="no teacher")
def test_drive_prints_the_statistics_as_json():
    proc = run("drive", "--site", "flat", "--cmd", "0.5,0,0", "--seconds", "2",
               "--controller", "llc-teacher", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    for key in ("distance_m", "mean_speed_mps", "tracking_error_mps", "yaw_rate_error_radps",
                "cot_mech", "falls", "wheel_contact_ratio"):
        assert key in out
    assert out["seconds"] == pytest.approx(2.0, abs=0.03)
