"""A teacher told a fixed joint friction (policies/llc/training/told.py): the recipe's told
teacher, and the told PPO of its stairs teacher."""

import json
from dataclasses import replace

import numpy as np
import pytest
import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError
from policies.llc import layout
from policies.llc.policy import LLCPolicy, model_kwargs
from policies.llc.training.recipe import TeacherConfig
from policies.llc.training.runs import training_state_path
from policies.llc.training.teacher import teacher_architecture, train_teacher
from policies.llc.training.told import (
    FRICTION_COLUMNS,
    TOLD_TEACHER_GROUP,
    tell_joint_friction,
    told_observation,
    told_state_dict,
)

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


def _robots_own_friction(n: int = 8) -> np.ndarray:
    obs = np.random.default_rng(0).normal(size=(n, layout.TEACHER_OBS_DIM))
    obs[:, FRICTION_COLUMNS] = np.random.default_rng(1).uniform(0, 0.6, (n, 2))
    return obs


def test_the_told_teacher_acts_as_the_teacher_reading_the_told_friction(tmp_path):
    out = tmp_path / "told" / "llc_teacher.pt"
    result = tell_joint_friction(TEACHER, 0.15, 0.45, out, {"stage": "told"})
    assert result == {"out": str(out), "c1_nms_per_rad": 0.15, "c2_nm": 0.45}
    teacher, told = LLCPolicy(TEACHER, 8), LLCPolicy(out, 8)
    obs = _robots_own_friction()
    reading = obs.copy()
    reading[:, FRICTION_COLUMNS] = 0.15, 0.45
    assert np.abs(told.act(obs) - teacher.act(reading)).max() < 1e-5
    assert np.abs(told.act(obs) - teacher.act(obs)).max() > 0.01  # the robots' own: not so
    meta = json.loads(out.with_suffix(".json").read_text())
    assert meta["told_joint_friction"] == {"c1_nms_per_rad": 0.15, "c2_nm": 0.45}
    assert meta["stage"] == "told" and meta["iterations"] == 2551  # the teacher's, kept


def test_the_committed_told_teacher_is_the_committed_teacher_told():
    committed = LLCPolicy(CHECKPOINT_DIR / "llc_teacher_told.pt", 8)
    reading = _robots_own_friction()
    reading[:, FRICTION_COLUMNS] = 0.15, 0.45
    assert np.abs(committed.act(_robots_own_friction())
                  - LLCPolicy(TEACHER, 8).act(reading)).max() < 1e-5


def test_a_bad_telling_is_refused_and_writes_nothing(tmp_path):
    before = TEACHER.read_bytes()
    with pytest.raises(ValueError, match="that is the teacher"):
        tell_joint_friction(TEACHER, 0.1, 0.3, TEACHER)
    with pytest.raises(ValueError, match="C1 -0.1"):
        tell_joint_friction(TEACHER, -0.1, 0.3, tmp_path / "a.pt")
    with pytest.raises(CheckpointError, match="not a teacher checkpoint"):
        tell_joint_friction(CHECKPOINT_DIR / "llc_student.pt", 0.1, 0.3, tmp_path / "b.pt")
    with pytest.raises(CheckpointError, match="checkpoint not found"):
        tell_joint_friction(tmp_path / "none.pt", 0.1, 0.3, tmp_path / "c.pt")
    assert TEACHER.read_bytes() == before and not list(tmp_path.glob("*"))


def test_told_observation_replaces_only_the_friction_columns():
    obs = np.arange(2 * layout.TEACHER_OBS_DIM, dtype=float).reshape(2, -1)
    told = told_observation(obs, (0.15, 0.45))
    # 3 + 3 + 12 + 12 + 4 + 16 + 3 + 2 + 3 + 4 + 4 + 12 + 1 = 79 values before it
    assert (FRICTION_COLUMNS.start, FRICTION_COLUMNS.stop) == (79, 81)
    assert (told[:, FRICTION_COLUMNS] == [0.15, 0.45]).all()
    keep = np.ones(layout.TEACHER_OBS_DIM, dtype=bool)
    keep[FRICTION_COLUMNS] = False
    assert np.array_equal(told[:, keep], obs[:, keep]) and obs[0, 79] != 0.15


@pytest.mark.slow
def test_a_told_ppo_stage_exports_the_actor_it_trained_folded(tmp_path):
    cfg = TeacherConfig(iterations=2, save_interval=1, num_steps_per_env=4)
    cfg = replace(cfg, env=replace(cfg.env, num_envs=8, num_threads=1,
                                   actor_told_friction=(0.15, 0.45)))
    out = tmp_path / "llc_teacher.pt"
    train_teacher(cfg, tmp_path / "run", out, stage="stairs")
    state = torch.load(training_state_path(out), weights_only=False)["actor_state_dict"]
    group = TOLD_TEACHER_GROUP
    actor = MLPModel(TensorDict({group: torch.zeros(1, layout.TEACHER_OBS_DIM)}, batch_size=[1]),
                     {"actor": [group]}, "actor", layout.NUM_ACTIONS,
                     **model_kwargs(teacher_architecture(cfg)))
    actor.load_state_dict(state)
    obs = _robots_own_friction()
    told = told_observation(obs, (0.15, 0.45))
    trained = actor(TensorDict({group: torch.as_tensor(told, dtype=torch.float32)},
                               batch_size=[8])).detach().numpy()
    own = actor(TensorDict({group: torch.as_tensor(obs, dtype=torch.float32)},
                           batch_size=[8])).detach().numpy()
    assert np.abs(own - trained).max() > 0.005  # the same actor shown their own: not so
    # the exported teacher, shown each robot's own friction, acts as the actor told it
    assert np.abs(LLCPolicy(out, 8).act(obs) - trained).max() < 1e-5
