"""Two-iteration smoke runs of both HLC stages (`citynav train hlc`), resume, and the loading
rules of the exported checkpoint (layout, LLC hash)."""

import json
import shutil

import numpy as np
import pytest
from typer.testing import CliRunner

from cli.main import app
from policies.checkpoints import CheckpointError
from policies.hlc import layout as L
from policies.hlc.observation import HLCObserver
from policies.hlc.policy import LLC_CHECKPOINT, HLCPolicy


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """Both stages, two iterations each, on a handful of robots."""
    root = tmp_path_factory.mktemp("hlc")
    out = root / "hlc.pt"
    cli = CliRunner()
    for stage, envs in (("surrogate", "16"), ("full", "2")):
        result = cli.invoke(app, ["train", "hlc", "--stage", stage, "--iterations", "2",
                                  "--num-envs", envs, "--runs", str(root / "runs"),
                                  "--out", str(out), "--json"])
        assert result.exit_code == 0, result.output
    return out


def test_both_stages_export_their_record(trained):
    meta = json.loads(trained.with_suffix(".json").read_text())
    assert meta["kind"] == "hlc" and meta["stage"] == "full"
    assert [s["stage"] for s in meta["stages"]] == ["surrogate", "full"]
    # 2 iterations x 24 steps x 16 robots, then 2 x 64 steps x 2 robots
    assert [s["env_steps"] for s in meta["stages"]] == [768, 256]
    assert meta["env_steps"] == 1024
    assert meta["llc_sha256"] == meta["architecture"]["llc_sha256"]
    assert meta["layout"]["action_bounds"] == [[-1.0, 2.0], [-0.75, 0.75], [-1.25, 1.25]]


def test_exported_policy_acts_within_bounds(trained):
    policy = HLCPolicy(trained)
    obs = HLCObserver(3)
    obs.reset([0, 1, 2], np.zeros((3, 2)))
    td = obs.observe(np.random.default_rng(0).uniform(-1, 1, (3, L.SCAN_POINTS)),
                     np.zeros((3, 2)), np.zeros(3), np.ones((3, 2)), np.ones((3, 2)),
                     np.zeros((3, L.LLC_HIDDEN), np.float32))
    command = policy.act(td)
    assert command.shape == (3, 3) and np.isfinite(command).all()
    assert (command >= L.ACTION_LOW).all() and (command <= L.ACTION_HIGH).all()


def test_full_stage_needs_the_surrogate_export(tmp_path):
    result = CliRunner().invoke(app, ["train", "hlc", "--stage", "full", "--iterations", "1",
                                      "--runs", str(tmp_path / "runs"),
                                      "--out", str(tmp_path / "hlc.pt")])
    assert result.exit_code != 0 and "surrogate" in result.output


def test_loading_refuses_another_llc(trained, tmp_path):
    other = tmp_path / "llc_other.pt"
    shutil.copy(LLC_CHECKPOINT, other)
    with other.open("ab") as f:  # any change to the file is another LLC
        f.write(b"\0")
    with pytest.raises(CheckpointError, match="sha256"):
        HLCPolicy(trained, llc_checkpoint=other)


def test_loading_refuses_a_missing_checkpoint(tmp_path):
    with pytest.raises(CheckpointError, match="not found"):
        HLCPolicy(tmp_path / "hlc.pt")
