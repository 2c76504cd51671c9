"""The command line as users call it: a real process, JSON on stdout, reasons on stderr."""

import json
import subprocess
import sys

import pytest


def citynav(*args, check=True):
    proc = subprocess.run([sys.executable, "-m", "cli.main", *args], capture_output=True,
                          text=True, timeout=300)
    if check:
        assert proc.returncode == 0, proc.stderr
    return proc


def test_sites_lists_default_and_flat():
    out = json.loads(citynav("sites", "--json").stdout)
    assert {"default", "flat"} <= set(out["sites"])


def test_unknown_site_fails_with_one_line_reason(tmp_path):
    proc = citynav("prescan", "--site", "nowhere", "--maps", str(tmp_path), check=False)
    assert proc.returncode != 0
    assert proc.stderr.strip().startswith("error:") and "nowhere" in proc.stderr
    assert proc.stdout == ""


@pytest.mark.slow
def test_bench_sim_prints_its_figures():
    out = json.loads(citynav("bench", "sim", "--quick", "--json").stdout)
    for key in ("realtime_factor", "lidar_ms_per_scan", "dome_lidar_ms_per_scan"):
        assert out[key] > 0
    assert 50 <= out["robot_mass_kg"] <= 60
    assert 0.5 <= out["standing_base_height_m"] <= 0.6
