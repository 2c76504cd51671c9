"""`citynav train llc-pick`: a run's saved model_N.pt exported as a policy checkpoint."""

import json
from dataclasses import replace

import pytest
import torch
from typer.testing import CliRunner

from cli.main import app
from policies.checkpoints import CheckpointError
from policies.llc.pick import pick_checkpoint
from policies.llc.policy import LLCPolicy
from policies.llc.train import (
    TeacherTrainConfig,
    train_teacher,
    training_state_path,
    with_overrides,
)


@pytest.fixture(scope="module")
def teacher_run(tmp_path_factory):
    """Three tiny PPO iterations, saving after each: model_0.pt .. model_2.pt."""
    root = tmp_path_factory.mktemp("run")
    cfg = with_overrides(replace(TeacherTrainConfig(), iterations=3, save_interval=1,
                                 num_steps_per_env=4), num_envs=8, num_threads=1)
    train_teacher(cfg, root / "run", root / "llc_teacher.pt")
    return cfg, root / "run", root / "llc_teacher.pt"


def test_the_picked_checkpoint_holds_that_iteration_and_goes_on_from_it(teacher_run, tmp_path):
    cfg, run_dir, like = teacher_run
    state = torch.load(run_dir / "model_1.pt", weights_only=True)
    out = tmp_path / "picked" / "llc_teacher.pt"
    assert pick_checkpoint(run_dir, 1, like, out)["iterations"] == 2
    policy = LLCPolicy(out)
    for key, value in state["actor_state_dict"].items():
        assert torch.equal(policy.model.state_dict()[key], value)
    # not the run's last weights, which `like` holds
    last = LLCPolicy(like).model.state_dict()["mlp.6.weight"]
    assert not torch.equal(policy.model.state_dict()["mlp.6.weight"], last)
    meta, like_meta = (json.loads(p.with_suffix(".json").read_text()) for p in (out, like))
    assert meta["iterations"] == 2 and like_meta["iterations"] == 3
    assert meta["env_steps"] == 2 * 4 * 8  # two iterations of 4 steps on 8 robots
    assert meta["picked"]["run_checkpoint"] == str(run_dir / "model_1.pt")
    assert meta["config"] == like_meta["config"] and meta["layout"] == like_meta["layout"]
    assert torch.load(training_state_path(out), weights_only=True)["iter"] == 1
    # a new stage from the pick starts at its third iteration
    summary = train_teacher(replace(cfg, iterations=3), tmp_path / "stage", tmp_path / "s.pt",
                            new_stage_from=out)
    sittings = json.loads((tmp_path / "s.json").read_text())["sittings"]
    assert summary["iterations"] == 3 and sittings[0]["start_iteration"] == 2


def test_a_bad_pick_is_refused_with_a_message_and_writes_nothing(teacher_run, tmp_path):
    _, run_dir, like = teacher_run
    before = like.read_bytes()
    cases = [(["--iteration", "7", "--out", str(tmp_path / "a.pt")],
              "model_7.pt: no such checkpoint in the run"),
             (["--iteration", "1", "--out", str(like)], "that is --like"),
             (["--iteration", "1", "--out", str(tmp_path / "b.pt"), "--like",
               str(tmp_path / "none.pt")], "none.pt: checkpoint not found")]
    for args, reason in cases:
        result = CliRunner().invoke(app, ["train", "llc-pick", str(run_dir), "--like", str(like),
                                          *args])
        assert result.exit_code != 0 and reason in result.stderr
    assert like.read_bytes() == before and not list(tmp_path.glob("*.pt"))
    torch.save({"student_state_dict": {}}, tmp_path / "model_4.pt")
    with pytest.raises(CheckpointError, match="no actor_state_dict"):
        pick_checkpoint(tmp_path, 4, like, tmp_path / "c.pt")
