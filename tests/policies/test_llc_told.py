"""`citynav train llc-tell`: a teacher told a fixed joint friction (policies/llc/told.py)."""

import json

import numpy as np
import torch
from typer.testing import CliRunner

from cli.main import app
from policies.checkpoints import CHECKPOINT_DIR
from policies.llc import layout
from policies.llc.policy import LLCPolicy
from policies.llc.told import told_state_dict
from policies.llc.widen import term_slices

TEACHER = CHECKPOINT_DIR / "llc_teacher.pt"


def test_the_told_columns_are_folded_into_the_first_layers_bias_by_hand():
    # three observations, the last one told 2.0; normalized it reads (2 - 1) / (0.99 + 0.01)
    state = {"obs_normalizer._mean": torch.tensor([[0.0, 0.0, 1.0]]),
             "obs_normalizer._std": torch.tensor([[1.0, 1.0, 0.99]]),
             "mlp.0.weight": torch.tensor([[1.0, 2.0, 3.0], [0.0, -1.0, 0.5]]),
             "mlp.0.bias": torch.tensor([0.1, 0.2])}
    told = told_state_dict(state, slice(2, 3), torch.tensor([2.0]))
    assert torch.allclose(told["mlp.0.bias"], torch.tensor([0.1 + 3.0, 0.2 + 0.5]))
    assert torch.equal(told["mlp.0.weight"], torch.tensor([[1.0, 2.0, 0.0], [0.0, -1.0, 0.0]]))
    assert state["mlp.0.bias"][0] == 0.1  # the teacher's own weights are left as they were


def test_the_told_teacher_acts_as_the_teacher_reading_the_told_friction(tmp_path):
    out = tmp_path / "told" / "llc_teacher.pt"
    result = CliRunner().invoke(app, ["train", "llc-tell", str(TEACHER), "--c1", "0.15",
                                      "--c2", "0.45", "--out", str(out)])
    assert result.exit_code == 0, result.stderr
    teacher, told = LLCPolicy(TEACHER, 8), LLCPolicy(out, 8)
    columns = term_slices(layout.group_terms("teacher"))["actuator_friction"]
    obs = np.random.default_rng(0).normal(size=(8, teacher.obs_dim))
    obs[:, columns] = np.random.default_rng(1).uniform(0, 0.6, (8, 2))  # each robot its own
    reading = obs.copy()
    reading[:, columns] = 0.15, 0.45
    assert np.abs(told.act(obs) - teacher.act(reading)).max() < 1e-5
    assert np.abs(told.act(obs) - teacher.act(obs)).max() > 0.01  # the robots' own: not so
    meta = json.loads(out.with_suffix(".json").read_text())
    assert meta["told_joint_friction"]["c1_nms_per_rad"] == 0.15
    assert meta["told_joint_friction"]["teacher"] == str(TEACHER)


def test_a_bad_telling_is_refused_and_writes_nothing(tmp_path):
    before = TEACHER.read_bytes()
    cases = [([str(TEACHER), "--out", str(TEACHER)], "that is the teacher"),
             ([str(TEACHER), "--c1", "-0.1", "--out", str(tmp_path / "a.pt")], "C1 -0.1"),
             ([str(CHECKPOINT_DIR / "llc_student.pt"), "--out", str(tmp_path / "b.pt")],
              "not a teacher checkpoint"),
             ([str(tmp_path / "none.pt"), "--out", str(tmp_path / "c.pt")],
              "checkpoint not found")]
    for args, reason in cases:
        args = args if "--c1" in args else [*args, "--c1", "0.1"]
        result = CliRunner().invoke(app, ["train", "llc-tell", *args, "--c2", "0.3"])
        assert result.exit_code != 0 and reason in result.stderr, result.stderr
    assert TEACHER.read_bytes() == before and not list(tmp_path.glob("*"))
