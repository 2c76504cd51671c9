import pytest
import torch
from typer.testing import CliRunner

from bench.llc_run import probe, run_checkpoints, run_llc_run_bench
from cli.main import app
from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout
from policies.llc.config import LLCEnvConfig
from policies.llc.env import LLCEnv
from policies.llc.policy import LLCPolicy
from sim.robot import constants as rc

TEACHER = CHECKPOINT_DIR / "llc_teacher.pt"


def test_checkpoints_are_taken_by_iteration_every_kth_and_the_last(tmp_path):
    for name in ("model_10.pt", "model_2.pt", "model_30.pt", "model_x.pt", "curriculum.json"):
        (tmp_path / name).write_bytes(b"")
    assert [i for i, _ in run_checkpoints(tmp_path)] == [2, 10, 30]
    assert [i for i, _ in run_checkpoints(tmp_path, every=2)] == [2, 30]
    assert [i for i, _ in run_checkpoints(tmp_path, every=5)] == [2, 30]
    with pytest.raises(ValueError, match="every 0: expected 1 or more"):
        run_checkpoints(tmp_path, every=0)
    with pytest.raises(CheckpointError, match="no model_N.pt checkpoints"):
        run_checkpoints(tmp_path / "missing")


def test_a_run_bench_probes_each_checkpoint_with_its_own_weights(tmp_path):
    """A runner state holding the committed teacher's weights probes exactly as the committed
    teacher; one holding other weights (the output layer zeroed: the bare gait prior) does
    not, and a student's state is refused with a message."""
    weights = load_checkpoint(TEACHER, layout.expected_signature)["state_dict"]
    torch.save({"actor_state_dict": weights, "iter": 5}, tmp_path / "model_5.pt")
    prior = {k: torch.zeros_like(v) if k.startswith("mlp.6") else v for k, v in weights.items()}
    torch.save({"actor_state_dict": prior, "iter": 9}, tmp_path / "model_9.pt")
    rows = run_llc_run_bench(tmp_path, TEACHER, seconds=3.0)["checkpoints"]
    assert [r["iteration"] for r in rows] == [5, 9]
    teacher = LLCPolicy(TEACHER, 45)
    env = LLCEnv(LLCEnvConfig(num_envs=45, seed=11, resample_probability=0.0,
                              physics_dt=rc.PHYSICS_DT, gait_lateral_lift=teacher.lateral_lift))
    assert rows[0] == {"iteration": 5, **probe(env, teacher, 11, seconds=3.0)}
    # the committed teacher tracks its grid within the 0.15 m/s and cruises near 1.5
    assert rows[0]["flat_tracking_error_mps"] < 0.15
    assert abs(rows[0]["mean_speed_flat_1p5mps"] - 1.5) < 0.1
    assert 0.05 < rows[0]["cot_flat_1p5mps"] < 0.2
    assert rows[1]["flat_tracking_error_mps"] > rows[0]["flat_tracking_error_mps"] + 0.05


def test_a_student_run_probed_like_a_teacher_is_refused_with_a_message(tmp_path):
    weights = load_checkpoint(TEACHER, layout.expected_signature)["state_dict"]
    torch.save({"student_state_dict": weights}, tmp_path / "model_12.pt")
    result = CliRunner().invoke(app, ["bench", "llc-run", str(tmp_path), "--like", str(TEACHER)])
    assert result.exit_code != 0 and result.stdout == ""
    assert "model_12.pt: no actor_state_dict (not a teacher run" in result.stderr
    (tmp_path / "model_12.pt").write_bytes(b"truncated")
    result = CliRunner().invoke(app, ["bench", "llc-run", str(tmp_path), "--like", str(TEACHER)])
    assert result.exit_code != 0 and "model_12.pt: not a readable runner state" in result.stderr
