"""Widening a teacher's training state to a layout with added observation terms."""

import json
from dataclasses import replace

import pytest
import torch
from rsl_rl.models import MLPModel
from tensordict import TensorDict

from policies.checkpoints import CheckpointError
from policies.llc import layout
from policies.llc.train import (
    TeacherTrainConfig,
    model_kwargs,
    teacher_architecture,
    train_teacher,
    training_state_path,
    with_overrides,
)
from policies.llc.widen import WidenError, old_columns, widen_model, widen_training_state

OLD = [("command", 3), ("heights", 2)]
NEW = [("command", 3), ("gait_phase", 2), ("heights", 2)]


def test_old_columns_move_behind_the_added_term():
    columns, width = old_columns(OLD, NEW)
    assert columns.tolist() == [0, 1, 2, 5, 6] and width == 7


@pytest.mark.parametrize("new, message", [
    ([("command", 3)], "missing"),
    ([("heights", 2), ("command", 3)], "reordered"),
    ([("command", 3), ("heights", 3)], "changed size: 2 -> 3"),
])
def test_anything_but_an_addition_is_refused(new, message):
    with pytest.raises(WidenError, match=message):
        old_columns(OLD, new)


def _actor(obs_dim: int) -> MLPModel:
    arch = {**teacher_architecture(TeacherTrainConfig()), "hidden_dims": [8, 8]}
    obs = TensorDict({"teacher": torch.zeros(1, obs_dim)}, batch_size=[1])
    return MLPModel(obs, {"actor": ["teacher"]}, "actor", 4, **model_kwargs(arch))


def test_the_widened_network_acts_as_before_whatever_the_new_terms_say():
    torch.manual_seed(0)
    old = _actor(5)
    old.update_normalization(TensorDict({"teacher": 3.0 + 2.0 * torch.randn(64, 5)},
                                        batch_size=[64]))
    columns, width = old_columns(OLD, NEW)
    new = _actor(width)
    new.load_state_dict(widen_model(old.state_dict(), columns, width))
    old.eval(), new.eval()
    x = torch.randn(16, 5)
    wide = 10.0 * torch.randn(16, width)  # the gait columns get anything at all
    wide[:, columns] = x
    with torch.no_grad():
        expected = old(TensorDict({"teacher": x}, batch_size=[16]))
        got = new(TensorDict({"teacher": wide}, batch_size=[16]))
    assert torch.allclose(got, expected, atol=1e-5)
    assert new.state_dict()["mlp.0.weight"][:, 3:5].abs().max() == 0.0


def test_adam_moments_widen_with_their_weights():
    torch.manual_seed(0)
    old = _actor(5)
    optimizer = torch.optim.Adam(old.parameters(), lr=1e-3)
    old(TensorDict({"teacher": torch.randn(4, 5)}, batch_size=[4])).sum().backward()
    optimizer.step()
    state = {"actor_state_dict": old.state_dict(), "critic_state_dict": old.state_dict(),
             "optimizer_state_dict": optimizer.state_dict(), "iter": 7, "infos": {}}
    wide = widen_training_state(state, OLD, NEW)
    new = _actor(7)
    new.load_state_dict(wide["actor_state_dict"])
    new_optimizer = torch.optim.Adam(new.parameters(), lr=1e-3)
    new_optimizer.load_state_dict(wide["optimizer_state_dict"])  # shapes fit
    first = [m for m in wide["optimizer_state_dict"]["state"].values()
             if m["exp_avg"].shape == (8, 7)]
    assert len(first) == 1 and first[0]["exp_avg"][:, 3:5].abs().max() == 0.0
    assert torch.equal(first[0]["exp_avg"][:, [0, 1, 2, 5, 6]],
                       next(m["exp_avg"] for m in state["optimizer_state_dict"]["state"].values()
                            if m["exp_avg"].shape == (8, 5)))
    assert wide["iter"] == 7


@pytest.mark.slow
def test_a_teacher_trained_without_the_gait_clock_goes_on_with_it(tmp_path):
    cfg = with_overrides(replace(TeacherTrainConfig(), iterations=2, save_interval=1,
                                 num_steps_per_env=4), num_envs=8, num_threads=1)
    source = tmp_path / "old" / "llc_teacher.pt"
    train_teacher(cfg, tmp_path / "old_run", source)
    # make it a checkpoint of the layout before the gait clock: drop the term's columns
    terms = [t for t in layout.TEACHER_TERMS if t[0] != "gait_phase"]
    keep, _ = old_columns(terms, layout.TEACHER_TERMS)
    state = torch.load(training_state_path(source), weights_only=True)
    for model in ("actor_state_dict", "critic_state_dict"):
        for key, value in state[model].items():
            if value.dim() == 2 and value.shape[-1] == layout.TEACHER_OBS_DIM:
                state[model][key] = value[:, keep]
    for moments in state["optimizer_state_dict"]["state"].values():
        for key, value in moments.items():
            if value.dim() == 2 and value.shape[-1] == layout.TEACHER_OBS_DIM:
                moments[key] = value[:, keep]
    torch.save(state, training_state_path(source))
    meta = json.loads(source.with_suffix(".json").read_text())
    meta["layout"]["teacher_terms"] = [list(t) for t in terms]
    source.with_suffix(".json").write_text(json.dumps(meta))

    out = tmp_path / "llc_teacher.pt"
    summary = train_teacher(replace(cfg, iterations=3), tmp_path / "run", out, widen_from=source)
    assert summary["iterations"] == 3  # goes on from the source's two iterations
    sittings = json.loads(out.with_suffix(".json").read_text())["sittings"]
    assert [x["start_iteration"] for x in sittings] == [0, 2]

    # a term the code no longer has, and a layout that does not fit the training state
    renamed = [["angular_rate", 3], *meta["layout"]["teacher_terms"][1:]]
    for old_terms, message in [(renamed, "missing"), (renamed[1:], "287 inputs, its layout 284")]:
        meta["layout"]["teacher_terms"] = old_terms
        source.with_suffix(".json").write_text(json.dumps(meta))
        with pytest.raises(CheckpointError, match=f"cannot widen to this layout: .*{message}"):
            train_teacher(cfg, tmp_path / "another_run", out, widen_from=source)


def test_a_new_stage_goes_on_from_a_teacher_with_its_own_budget_and_lift(tmp_path):
    cfg = with_overrides(replace(TeacherTrainConfig(), iterations=2, save_interval=1,
                                 num_steps_per_env=4), num_envs=8, num_threads=1)
    source = tmp_path / "stage1" / "llc_teacher.pt"
    train_teacher(cfg, tmp_path / "stage1_run", source)
    # say its stage took 7000 s of the 7200: going on with it trains no more iterations
    first = json.loads(source.with_suffix(".json").read_text())
    first["sittings"][0]["wall_clock_s"] = 7000
    source.with_suffix(".json").write_text(json.dumps(first))
    spent = replace(cfg, iterations=4)
    assert train_teacher(spent, tmp_path / "widened_run", tmp_path / "w.pt",
                         widen_from=source)["iterations"] == 2
    out = tmp_path / "stage2" / "llc_teacher.pt"
    summary = train_teacher(with_overrides(replace(spent, iterations=3), gait_lateral_lift=0.5),
                            tmp_path / "stage2_run", out, new_stage_from=source)
    assert summary["iterations"] == 3  # on from the source's two, on a budget of its own
    meta = json.loads(out.with_suffix(".json").read_text())
    assert [x["start_iteration"] for x in meta["sittings"]] == [2]
    assert meta["earlier_stages"][0]["iterations"] == 2
    assert meta["earlier_stages"][0]["lateral_lift"] == 0.25
    assert meta["earlier_stages"][0]["sittings"] == first["sittings"]
    assert layout.lateral_lift_of(meta["layout"]) == 0.5

    # a stage that halves the source's action std; a resume of its run does not halve it again
    def std(checkpoint):
        return torch.load(checkpoint, weights_only=True)["state_dict"]["distribution.std_param"]

    halved = tmp_path / "stage2b" / "llc_teacher.pt"
    train_teacher(replace(spent, iterations=3, stage_std_scale=0.5), tmp_path / "stage2b_run",
                  halved, new_stage_from=source)
    # one PPO iteration moves each std by at most 20 Adam steps of 1e-3
    assert torch.allclose(std(halved), 0.5 * std(source), atol=0.025)
    first_std = std(halved)
    train_teacher(replace(spent, iterations=4, stage_std_scale=0.5), tmp_path / "stage2b_run",
                  halved, new_stage_from=source)
    assert torch.allclose(std(halved), first_std, atol=0.025)
    assert (std(source) - first_std).min() > 0.1
    # learned, the std moved in that iteration; held, it stays exactly where it was
    before = std(halved)
    assert not torch.equal(before, first_std)
    train_teacher(replace(spent, iterations=5, hold_std=True), tmp_path / "stage2b_run", halved)
    assert torch.equal(std(halved), before)
    with pytest.raises(ValueError, match="widen_from or new_stage_from"):
        train_teacher(cfg, tmp_path / "r", out, widen_from=source, new_stage_from=source)
