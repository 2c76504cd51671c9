import json
import subprocess
import sys

import numpy as np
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


def test_drive_cot_counts_the_settled_drive_only():
    # 2 s at 50 Hz on a 50 kg robot: the first second accelerates at 400 W, the second rolls
    # at 1 m/s on 49.05 W: COT 49.05 / (50 x 9.81 x 1) = 0.1 (the start-up would read ~0.8)
    from policies.llc.drive import DriveLog, summarize

    t = np.arange(100) * 0.02
    v = np.zeros((100, 3))
    v[:, 0] = np.minimum(t / 0.5, 1.0)
    log = DriveLog(time=list(t), v_base=list(v), omega=list(np.zeros((100, 3))),
                   positive_power=list(np.where(t < 1.0, 400.0, 49.05)),
                   wheel_contacts=list(np.ones((100, 4))), position=list(np.zeros((100, 3))))
    out = summarize(log, np.array([1.0, 0.0, 0.0]), 50.0, 0, "llc", "flat")
    assert out["cot_mech"] == pytest.approx(0.1, abs=2e-3)
    assert out["mean_speed_mps"] == pytest.approx(1.0, abs=0.01)
