"""SPL by hand, the held-out episodes, and `citynav bench spl` end to end."""

import json
import sys

import numpy as np
import pytest
from typer.testing import CliRunner

from bench.spl import SplBenchError, run_spl_bench, world_tasks
from cli.main import app
from policies.checkpoints import CHECKPOINT_DIR
from policies.hlc.episodes import (
    HELD_OUT_SEED0,
    EpisodeResult,
    EpisodeSpec,
    held_out_episodes,
    length_bin,
    spl_summary,
    spl_terms,
)
from sim.wfc_world import GeneratedWorld

runner = CliRunner()
HLC_CHECKPOINT = CHECKPOINT_DIR / "hlc.pt"


def spec(geodesic_m: float) -> EpisodeSpec:
    return EpisodeSpec(world_seed=HELD_OUT_SEED0, start=(0.0, 0.0, 0.0), goal=(1.0, 0.0),
                       path=np.zeros((2, 2)), geodesic_m=geodesic_m, box_seed=0)


def result(success: bool, driven: float) -> EpisodeResult:
    return EpisodeResult(success=success, path_length_m=driven, time_s=10.0, fell=False,
                         collided=False)


def test_spl_by_hand():
    specs = [spec(6.0), spec(8.0), spec(12.0), spec(15.0), spec(5.0)]
    results = [result(True, 7.5), result(False, 3.0), result(True, 12.0), result(True, 30.0),
               result(True, 4.0)]
    # S l / max(p, l): 6 / 7.5 = 0.8; a failure 0; 12 / 12 = 1; 15 / 30 = 0.5; and a path
    # driven shorter than the graph's (it cuts the corners of the tile centres) scores 1
    assert spl_terms(specs, results) == pytest.approx([0.8, 0.0, 1.0, 0.5, 1.0])
    summary = spl_summary(specs, results)
    assert summary["spl_5_10"] == pytest.approx((0.8 + 0.0 + 1.0) / 3)
    assert summary["success_5_10"] == pytest.approx(2 / 3)
    assert summary["spl_10_20"] == pytest.approx(0.75)
    assert summary["success_10_20"] == 1.0
    assert (summary["episodes_5_10"], summary["episodes_10_20"]) == (3, 2)


def test_length_bins_hold_their_lower_end_and_the_last_its_upper_one():
    assert [length_bin(v) for v in (4.99, 5.0, 9.99, 10.0, 20.0, 20.01)] == [-1, 0, 0, 1, 1, -1]


def test_held_out_episodes_are_graph_paths_of_both_bins_on_unseen_worlds():
    specs = held_out_episodes(6, per_world=4)
    assert [s.world_seed for s in specs] == [HELD_OUT_SEED0] * 4 + [HELD_OUT_SEED0 + 1] * 2
    assert [s.length_bin for s in specs] == [0, 1, 0, 1, 0, 1]
    world = GeneratedWorld.generate(HELD_OUT_SEED0)
    for s in specs[:4]:
        assert s.start[:2] == pytest.approx(s.path[0]) and s.goal == pytest.approx(s.path[-1])
        # every step of the path is a graph edge, and l_i is their length
        nodes = [world.node_at(p) for p in s.path]
        lengths = [world.graph.edges[a, b]["length"] for a, b in zip(nodes[:-1], nodes[1:],
                                                                         strict=True)]
        assert s.geodesic_m == pytest.approx(sum(lengths))
        assert -np.pi <= s.start[2] <= np.pi
    again = held_out_episodes(6, per_world=4)
    assert [(s.start, s.goal, s.box_seed) for s in again] == \
        [(s.start, s.goal, s.box_seed) for s in specs]
    tasks = world_tasks(specs, "planner", False)
    assert [(t.world_seed, len(t.specs)) for t in tasks] == [(HELD_OUT_SEED0, 4),
                                                            (HELD_OUT_SEED0 + 1, 2)]


def test_bench_spl_with_the_planner_end_to_end():
    out = runner.invoke(app, ["bench", "spl", "--navigator", "planner", "--quick", "--episodes",
                              "2", "--workers", "1", "--json"])
    assert out.exit_code == 0, out.output
    report = json.loads(out.stdout.strip().splitlines()[-1])
    assert report["episodes"] == 2
    assert (report["episodes_5_10"], report["episodes_10_20"]) == (1, 1)
    for key in ("spl_5_10", "success_5_10", "spl_10_20", "success_10_20"):
        assert 0.0 <= report[key] <= 1.0
    assert report["spl_5_10"] <= report["success_5_10"]
    assert report["falls"] + report["timeouts"] <= 2 and report["collisions"] <= 2
    assert report["physics_hz"] == 400 and report["navigator_step_ms"] > 0.0


@pytest.mark.skipif(not HLC_CHECKPOINT.exists(),
                    reason=f"no committed HLC yet ({HLC_CHECKPOINT} is written by "
                    "`citynav train hlc`)")
def test_bench_spl_with_the_hlc_end_to_end():
    out = runner.invoke(app, ["bench", "spl", "--navigator", "hlc", "--quick", "--episodes",
                              "2", "--workers", "1", "--json"])
    assert out.exit_code == 0, out.output
    report = json.loads(out.stdout.strip().splitlines()[-1])
    assert report["episodes"] == 2 and 0.0 <= report["spl_10_20"] <= 1.0
    assert 0.0 < report["hlc_step_ms"] < 50.0
    # the same episodes in the surrogate, and the gap between the two
    assert 0.0 <= report["spl_surrogate_10_20"] <= 1.0
    assert report["spl_gap_10_20"] == pytest.approx(
        report["spl_surrogate_10_20"] - report["spl_10_20"], abs=2e-3)
    out = runner.invoke(app, ["bench", "spl", "--navigator", "hlc", "--ablation", "memoryless",
                              "--quick", "--episodes", "1", "--workers", "1", "--json"])
    assert out.exit_code == 0, out.output
    assert json.loads(out.stdout.strip().splitlines()[-1])["ablation"] == "memoryless"


def test_unknown_navigators_ablations_and_a_missing_ray_are_named(monkeypatch):
    with pytest.raises(SplBenchError, match="planner"):
        run_spl_bench("dwa", episodes=1)
    with pytest.raises(SplBenchError, match="ablation of the HLC"):
        run_spl_bench("planner", episodes=1, ablation="memoryless")
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` fails as where it is absent
    with pytest.raises(SplBenchError, match="pip install ray"):
        run_spl_bench("planner", episodes=1, ray_address="auto")
