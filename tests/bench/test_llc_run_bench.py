import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from bench.llc_run import NoisyPolicy, probe, probe_env, run_checkpoints, run_llc_run_bench
from cli.main import app
from policies.checkpoints import CHECKPOINT_DIR, CheckpointError, load_checkpoint
from policies.llc import layout
from policies.llc.policy import LLCPolicy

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
    env = probe_env(teacher, TEACHER, 11)
    assert env.cfg.rewards.idle_leg_power == 0.004  # the committed teacher's scale, not 0
    assert rows[0] == {"iteration": 5, **probe(env, teacher, 11, seconds=3.0)}
    # the committed teacher tracks its grid within the 0.15 m/s and cruises near 1.5
    assert rows[0]["flat_tracking_error_mps"] < 0.15
    assert abs(rows[0]["mean_speed_flat_1p5mps"] - 1.5) < 0.1
    assert 0.05 < rows[0]["cot_flat_1p5mps"] < 0.2
    assert rows[1]["flat_tracking_error_mps"] > rows[0]["flat_tracking_error_mps"] + 0.05

    # with the training's exploration noise the same weights earn less a step of the cruise
    # and the legs work harder, the more so the wider the noise (thirty-fifth sitting, this
    # teacher at its own std: 5.65 against 6.00 and 21 W against 10; at twice it 4.63, 47 W)
    (tmp_path / "model_9.pt").unlink()
    clean = rows[0]
    noisy, noisier = (run_llc_run_bench(tmp_path, TEACHER, seconds=3.0, noise=n)["checkpoints"][0]
                      for n in (1.0, 2.0))
    assert noisy["cruise_reward_per_step"] < clean["cruise_reward_per_step"] - 0.2
    assert noisier["cruise_reward_per_step"] < noisy["cruise_reward_per_step"] - 0.5
    assert noisy["leg_power_w"] > 1.5 * clean["leg_power_w"]
    assert noisier["leg_power_w"] > 3 * clean["leg_power_w"]


class _StillPolicy:
    group, num_robots = "teacher", 4000

    def act(self, obs):
        return np.full((len(obs), 16), 0.5)


def test_noisy_actions_spread_around_the_mean_with_the_given_std():
    std = np.linspace(0.05, 0.3, 16)
    actions = NoisyPolicy(_StillPolicy(), std, seed=3).act(np.zeros((4000, 1)))
    assert np.allclose(actions.mean(0), 0.5, atol=4 * 0.3 / np.sqrt(4000))
    assert np.allclose(actions.std(0), std, rtol=0.05)
    with pytest.raises(ValueError, match="noise -1.0: expected a share of the action std"):
        run_llc_run_bench(CHECKPOINT_DIR, TEACHER, noise=-1.0)


def test_a_student_run_probed_like_a_teacher_is_refused_with_a_message(tmp_path):
    weights = load_checkpoint(TEACHER, layout.expected_signature)["state_dict"]
    torch.save({"student_state_dict": weights}, tmp_path / "model_12.pt")
    result = CliRunner().invoke(app, ["bench", "llc-run", str(tmp_path), "--like", str(TEACHER)])
    assert result.exit_code != 0 and result.stdout == ""
    assert "model_12.pt: no actor_state_dict (not a teacher run" in result.stderr
    (tmp_path / "model_12.pt").write_bytes(b"truncated")
    result = CliRunner().invoke(app, ["bench", "llc-run", str(tmp_path), "--like", str(TEACHER)])
    assert result.exit_code != 0 and "model_12.pt: not a readable runner state" in result.stderr
