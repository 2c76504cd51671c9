"""`citynav train llc-tell`: a teacher told a fixed joint friction (policies/llc/told.py)."""

import json
from dataclasses import replace

import numpy as np
import pytest
import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict
from typer.testing import CliRunner

from cli.main import app
from policies.checkpoints import CHECKPOINT_DIR
from policies.llc import layout
from policies.llc.pick import pick_checkpoint
from policies.llc.policy import LLCPolicy
from policies.llc.told import told_observation, told_state_dict
from policies.llc.train import (
    TeacherTrainConfig,
    model_kwargs,
    teacher_architecture,
    train_teacher,
    training_state_path,
    with_overrides,
)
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


def test_told_observation_replaces_only_the_friction_columns():
    obs = np.arange(2 * layout.TEACHER_OBS_DIM, dtype=float).reshape(2, -1)
    told = told_observation(obs, False, (0.15, 0.45))
    columns = term_slices(layout.group_terms("teacher"))["actuator_friction"]
    assert (told[:, columns] == [0.15, 0.45]).all()
    keep = np.ones(layout.TEACHER_OBS_DIM, dtype=bool)
    keep[columns] = False
    assert np.array_equal(told[:, keep], obs[:, keep]) and obs[0, columns.start] != 0.15


@pytest.mark.slow
def test_a_told_ppo_stage_exports_the_actor_it_trained_and_keeps_the_telling(tmp_path):
    cfg = with_overrides(replace(TeacherTrainConfig(), iterations=2, save_interval=1,
                                 num_steps_per_env=4), num_envs=8, num_threads=1,
                         actor_told_friction=(0.15, 0.45))
    out = tmp_path / "llc_teacher.pt"
    train_teacher(cfg, tmp_path / "run", out)
    state = torch.load(training_state_path(out), weights_only=False)["actor_state_dict"]
    group = layout.TOLD_TEACHER_GROUP
    actor = MLPModel(TensorDict({group: torch.zeros(1, layout.TEACHER_OBS_DIM)}, batch_size=[1]),
                     {"actor": [group]}, "actor", layout.NUM_ACTIONS,
                     **model_kwargs(teacher_architecture(cfg)))
    actor.load_state_dict(state)
    obs = np.random.default_rng(0).normal(size=(8, layout.TEACHER_OBS_DIM))
    columns = term_slices(layout.group_terms("teacher"))["actuator_friction"]
    obs[:, columns] = np.random.default_rng(1).uniform(0, 0.6, (8, 2))  # each robot its own
    told = told_observation(obs, False, (0.15, 0.45))
    trained = actor(TensorDict({group: torch.as_tensor(told, dtype=torch.float32)},
                               batch_size=[8])).detach().numpy()
    own = actor(TensorDict({group: torch.as_tensor(obs, dtype=torch.float32)},
                           batch_size=[8])).detach().numpy()
    assert np.abs(own - trained).max() > 0.005  # the same actor shown their own: not so
    # the exported teacher, shown each robot's own friction, acts as the actor told it
    assert np.abs(LLCPolicy(out, 8).act(obs) - trained).max() < 1e-5
    # ... and so does one of the run's checkpoints picked (llc-pick), folded as the export
    last = max(int(f.stem.split("_")[1]) for f in (tmp_path / "run").glob("model_*.pt"))
    picked = tmp_path / "picked" / "llc_teacher.pt"
    pick_checkpoint(tmp_path / "run", last, out, picked)
    assert np.abs(LLCPolicy(picked, 8).act(obs) - trained).max() < 1e-5
    # a sitting that goes on without --told-friction keeps the telling
    more = replace(TeacherTrainConfig(), iterations=3, save_interval=1, num_steps_per_env=4)
    train_teacher(with_overrides(more, num_envs=8, num_threads=1), tmp_path / "run", out,
                  given=frozenset())
    kept = json.loads(out.with_suffix(".json").read_text())["config"]["env"]
    assert kept["actor_told_friction"] == [0.15, 0.45]
