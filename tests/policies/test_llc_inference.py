"""The inference side of the LLC stands alone: importing the policy loads no training
module, and the shipped student's capabilities are read without its weights."""

import json
import subprocess
import sys

import pytest

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError
from policies.llc.policy import capabilities


def test_importing_the_policy_loads_no_training_module():
    code = ("import sys\n"
            "import policies.llc.policy, policies.llc.layout, policies.llc.observe, "
            "policies.llc.drive\n"
            "policies.llc.policy.LLCPolicy.load('llc')\n"
            "print(sorted(m for m in sys.modules if m.startswith('policies.')))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=CHECKPOINT_DIR.parents[1]).stdout
    loaded = eval(out)  # a printed list of module names
    assert "policies.llc.policy" in loaded and "policies.llc.drive" in loaded
    assert [m for m in loaded if m.startswith("policies.llc.training")] == []


def test_the_shipped_students_capabilities():
    assert capabilities() == {"max_step_up_m": 0.167, "max_step_down_m": 0.4,
                              "max_slope_deg": 25.0, "max_stair_riser_m": 0.067,
                              "source": "citynav bench llc --seed 1..6, minimum over seeds"}


def test_missing_or_partial_capabilities_are_refused(tmp_path):
    with pytest.raises(CheckpointError, match="llc_student.json: no readable capabilities"):
        capabilities(tmp_path)
    (tmp_path / "llc_student.json").write_text(json.dumps({"capabilities": {
        "max_step_up_m": 0.1, "max_slope_deg": "steep"}}))
    with pytest.raises(CheckpointError, match="lack max_step_down_m, max_slope_deg, "
                                              "max_stair_riser_m"):
        capabilities(tmp_path)
